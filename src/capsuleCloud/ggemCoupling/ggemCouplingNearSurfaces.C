/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Description
    The near-surface correction: a point x within a few 1/xi of a membrane
    that is not its own (another membrane's point, a wall face) sees the
    membrane's regularised sum with the error of a plane layer at its
    closest point y,

        u(x) += planeDefect(|x - y|) (I - n n).f(y),

    f the smoothed tangential density the own-surface operator uses; the
    error left is second order in 1/xi (curvature; docs/coupling.md).

\*---------------------------------------------------------------------------*/

#include "ggemCoupling.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace
{
    // The costs of a closest-point search in kernel evaluations of the
    // local sum (measured on the suspension box L = 32 on 2 ranks, N 12:
    // 26 ns per evaluation, 3.2 us per Gauss-Newton step): its scan of the
    // grid per grid point, and a Gauss-Newton step
    constexpr Foam::scalar nearestScanCost = 0.04;
    constexpr Foam::scalar nearestStepCost = 120;
}

void Foam::ggemCoupling::correctNearSurfaces
(
    const UList<point>& x,
    const pointBins& bins,
    const labelUList& owner,
    const labelUList& from,
    UList<vector>& u,
    scalarUList* work
) const
{
    if (!nearSurfaceCorrection_ || x.empty() || from.empty())
    {
        return;
    }

    const scalar range = kernel_.planeDefectRange();
    const boundBox targets(bins.bounds());

    for (const label ci : from)
    {
        const scalar R = capsuleRadii_[ci] + range;
        for (const vector& s : shifts_)
        {
            const point c = capsuleCentres_[ci] + s;
            if
            (
                !targets.overlaps
                (
                    boundBox(c - vector::uniform(R), c + vector::uniform(R))
                )
            )
            {
                continue;
            }
            const bool unshifted = magSqr(s) == 0;
            bins.forNeighbours
            (
                c,
                R,
                [&](const label p, const vector&, const scalar)
                {
                    // A membrane's own points: the local operator's
                    if (unshifted && owner.size() && owner[p] == ci)
                    {
                        return;
                    }
                    const surfaceProjection::foot y =
                        projection(ci).nearest(x[p] - s, range);
                    if (work)
                    {
                        (*work)[ci] +=
                            nearestScanCost
                           *(*capsules_)[ci].membrane().nPoints()
                          + nearestStepCost*y.iterations;
                    }
                    if (y.distance < range)
                    {
                        u[p] +=
                            kernel_.planeDefect(y.distance)
                           *(y.density - (y.density & y.n)*y.n);
                    }
                }
            );
        }
    }
}


// ************************************************************************* //
