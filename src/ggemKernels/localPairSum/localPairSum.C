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

#include "localPairSum.H"
#include "symmetricPairLoop.H"

#include <vector>

// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

namespace Foam
{

namespace
{

// A binned set of sources by component: positions and forces, and with
// pairs the other halves of the pairs summed at each
class sourceComponents
{
    label n_;
    std::vector<double> c_;
    labelList point_;

public:

    // Pointers to the components from source s on
    typedef pairComponents run;

    sourceComponents
    (
        const pointBins& bins,
        const UList<vector>& forces,
        const labelUList& origin,
        const bool pairs
    )
    :
        n_(bins.size()),
        c_((pairs ? 9 : 6)*std::size_t(n_), 0.0),
        point_(n_)
    {
        const pointField& y = bins.sortedPoints();
        const labelList& index = bins.sortedIndex();
        for (label s = 0; s < n_; ++s)
        {
            const vector& f = forces[index[s]];
            point_[s] = origin[index[s]];
            for (direction d = 0; d < 3; ++d)
            {
                c_[d*n_ + s] = y[s][d];
                c_[(3 + d)*n_ + s] = f[d];
            }
        }
    }

    run at(const label s)
    {
        double* c = c_.data() + s;
        double* u = c_.size() > 6*std::size_t(n_) ? c + 6*n_ : nullptr;
        return run
        {
            c, c + n_, c + 2*n_, c + 3*n_, c + 4*n_, c + 5*n_,
            u, u ? u + n_ : nullptr, u ? u + 2*n_ : nullptr
        };
    }

    // The pairs' other halves onto their points
    void addTo(UList<vector>& u) const
    {
        const double* ux = c_.data() + 6*n_;
        for (label s = 0; s < n_; ++s)
        {
            u[point_[s]] += vector(ux[s], ux[n_ + s], ux[2*n_ + s]);
        }
    }
};

} // End anonymous namespace


// The images and fixed forces of a run, one-sided: a += G_l(r).f_j (an
// image's mirror pair is its point's own, as it holds the images within
// the cut-off of its targets); returns the number within the cut-off
// (a loop of its own: addSymmetricPairs with its other half under a flag ran
// at 0.84-0.93 times the scalar sum's speed, its masked stores costing
// these runs the pairs' arithmetic; benchmarks/localSum)
GGEM_PAIR_LOOP_CLONES
static double addOneSided
(
    const label m,
    const sourceComponents::run& c,
    const point& x,
    const double rc2,
    const double* ab, const label n, const double invH,
    double a[3]
)
{
    const double x0 = x.x(), y0 = x.y(), z0 = x.z();
    const double *px = c.px, *py = c.py, *pz = c.pz;
    const double *fx = c.fx, *fy = c.fy, *fz = c.fz;
    double ax = 0, ay = 0, az = 0, count = 0;
    #pragma omp simd reduction(+:ax, ay, az, count)
    for (label s = 0; s < m; ++s)
    {
        const double rx = x0 - px[s], ry = y0 - py[s], rz = z0 - pz[s];
        double A, B;
        count += maskedRadial
        (
            rx*rx + ry*ry + rz*rz, rc2, ab, n, invH, A, B
        );
        const double bj = B*(rx*fx[s] + ry*fy[s] + rz*fz[s]);
        ax += A*fx[s] + bj*rx;
        ay += A*fy[s] + bj*ry;
        az += A*fz[s] + bj*rz;
    }
    a[0] += ax;
    a[1] += ay;
    a[2] += az;
    return count;
}

} // End namespace Foam


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField> Foam::localPairSum
(
    const screenedStokeslet& G,
    const pointBins& bins,
    const UList<vector>& sourceForces,
    const labelUList& origin,
    const UList<point>& x,
    const boolUList& mine,
    labelUList* evaluated
)
{
    return localPairSum
    (
        G, bins, sourceForces, origin, x, x.size(), mine, evaluated
    );
}


Foam::tmp<Foam::vectorField> Foam::localPairSum
(
    const screenedStokeslet& G,
    const pointBins& bins,
    const UList<vector>& sourceForces,
    const labelUList& origin,
    const UList<point>& x,
    const label nPoints,
    const boolUList& mine,
    labelUList* evaluated
)
{
    tmp<vectorField> tu(new vectorField(nPoints, Zero));
    vectorField& u = tu.ref();
    const label nReal = x.size();

    // The real points apart from the rest (images, fixed forces), each in
    // the bins' grid with every bin cut in eight (rows of bins closer to
    // the sphere: fewer candidates beyond the cut-off; the faster in
    // benchmarks/localSum), by component for the pair loops
    const label refine = 2;
    boolList real(bins.size(), false);
    SubList<bool>(real, nReal) = true;
    const pointBins realBins(bins, real, refine);
    for (bool& r : real)
    {
        r = !r;
    }
    const pointBins otherBins(bins, real, refine);
    real.clear();
    sourceComponents R(realBins, sourceForces, origin, true);
    sourceComponents O(otherBins, sourceForces, origin, false);

    // Each real point's place among them: the order of the real pairs
    labelList place(nReal);
    forAll(realBins.sortedIndex(), s)
    {
        place[realBins.sortedIndex()[s]] = s;
    }

    const radialTablePair& table = G.localTable();
    const double* ab = table.nodes();
    const label n = table.size();
    const double invH = table.inverseSpacing();
    const double rc = G.cutoff();
    const double rc2 = rc*rc;
    const vector u0(G.localVelocity(Zero, vector::one));   // G_l(0) = A(0) I

    for (label t = 0; t < nReal; ++t)
    {
        const label i = origin[t];
        if (mine.size() && !mine[i])
        {
            continue;
        }
        const point& xi = x[t];
        const vector& fi = sourceForces[t];
        const label q = place[t];

        // Its own point, then the real points after it in the bins' order
        // (pairs), then the images and fixed forces (one-sided)
        double a[3] =
            {u0.x()*fi.x(), u0.y()*fi.y(), u0.z()*fi.z()};
        double count = 1;
        realBins.forNeighbourRuns
        (
            xi, rc,
            [&](const label first, const label last)
            {
                const label s0 = max(first, q + 1);
                if (s0 < last)
                {
                    count += addSymmetricPairs
                    (
                        last - s0, R.at(s0), xi, fi, rc2, ab, n, invH, a
                    );
                }
            }
        );
        otherBins.forNeighbourRuns
        (
            xi, rc,
            [&](const label first, const label last)
            {
                count += addOneSided
                (
                    last - first, O.at(first), xi, rc2, ab, n, invH, a
                );
            }
        );
        u[i] += vector(a[0], a[1], a[2]);
        if (evaluated)
        {
            (*evaluated)[i] += label(count);
        }
    }

    // The other halves of the pairs
    R.addTo(u);
    return tu;
}


Foam::tmp<Foam::vectorField> Foam::localVelocityAt
(
    const screenedStokeslet& G,
    const pointBins& bins,
    const UList<vector>& sourceForces,
    const UList<point>& targets
)
{
    tmp<vectorField> tu(new vectorField(targets.size(), Zero));
    if (bins.size() == 0)
    {
        return tu;
    }
    vectorField& u = tu.ref();
    sourceComponents S(bins, sourceForces, identity(bins.size()), false);
    const radialTablePair& table = G.localTable();
    const double* ab = table.nodes();
    const label n = table.size();
    const double invH = table.inverseSpacing();
    const double rc = G.cutoff();
    forAll(targets, t)
    {
        double a[3] = {0, 0, 0};
        bins.forNeighbourRuns
        (
            targets[t], rc,
            [&](const label first, const label last)
            {
                addOneSided
                (
                    last - first, S.at(first), targets[t], rc*rc, ab, n,
                    invH, a
                );
            }
        );
        u[t] = vector(a[0], a[1], a[2]);
    }
    return tu;
}


// ************************************************************************* //
