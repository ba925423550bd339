/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "screenedForcing.H"
#include "pairLoopClones.H"

// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

namespace Foam
{

// sum f_s g(|x0 - x_s|) over the sources s of [first, last) within the
// cut-off (rc2 its square); g from the node values of its table against
// r^2 (n intervals)
GGEM_PAIR_LOOP_CLONES
static void addScreenedRun
(
    const label first,
    const label last,
    const double* c,
    const label nS,
    const double x0, const double y0, const double z0,
    const double rc2,
    const double* g, const label n, const double invH,
    double a[3]
)
{
    // The run from its first source (a loop from 0: GCC vectorises the
    // table's gathers only so)
    const label m = last - first;
    const double* px = c + first;
    const double* py = px + nS;
    const double* pz = py + nS;
    const double* fx = pz + nS;
    const double* fy = fx + nS;
    const double* fz = fy + nS;
    double ax = 0, ay = 0, az = 0;
    #pragma omp simd reduction(+:ax, ay, az)
    for (label s = 0; s < m; ++s)
    {
        const double rx = x0 - px[s], ry = y0 - py[s], rz = z0 - pz[s];
        const double r2 = rx*rx + ry*ry + rz*rz;
        // Beyond the cut-off: the weight times 0 (a mask, not a branch),
        // the table read within its range
        const double inside = (r2 < rc2);
        const double w =
            inside*radialTable::interpolate(g, n, invH, r2 < rc2 ? r2 : rc2);
        ax += w*fx[s];
        ay += w*fy[s];
        az += w*fz[s];
    }
    a[0] += ax;
    a[1] += ay;
    a[2] += az;
}

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::screenedForcing::screenedForcing
(
    const screenedStokeslet& G,
    const pointBins& bins,
    const UList<vector>& forces
)
:
    G_(G),
    bins_(bins),
    byComponent_(6*std::size_t(bins.size())),
    reach_()
{
    const pointField& x = bins.sortedPoints();
    const labelList& index = bins.sortedIndex();
    const label n = x.size();
    double* c = byComponent_.data();
    for (label s = 0; s < n; ++s)
    {
        const vector& f = forces[index[s]];
        for (direction d = 0; d < 3; ++d)
        {
            c[d*n + s] = x[s][d];
            c[(3 + d)*n + s] = f[d];
        }
    }
    if (n)
    {
        reach_ = boundBox(x, false);
        reach_.min() -= vector::uniform(G.cutoff());
        reach_.max() += vector::uniform(G.cutoff());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::screenedForcing::operator()(const point& x) const
{
    double a[3] = {0, 0, 0};
    if (bins_.size() == 0 || !reach_.contains(x))
    {
        return Zero;
    }
    const radialTable& g = G_.screeningTable();
    const double rc = G_.cutoff();
    const double invH = 1/g.spacing();
    const double* c = byComponent_.data();
    const label nS = bins_.size();
    bins_.forNeighbourRuns
    (
        x,
        rc,
        [&](const label first, const label last)
        {
            addScreenedRun
            (
                first, last, c, nS, x.x(), x.y(), x.z(), rc*rc,
                g.nodes().cdata(), g.size(), invH, a
            );
        }
    );
    return vector(a[0], a[1], a[2]);
}


// ************************************************************************* //
