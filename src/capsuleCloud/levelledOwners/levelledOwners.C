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

#include "levelledOwners.H"
#include "error.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::labelList Foam::levelledOwners
(
    const labelUList& preferred,
    const scalarUList& work,
    const UList<point>& x,
    const UList<boundBox>& boxes,
    const scalarUList& baseLoad
)
{
    const label nRanks = baseLoad.size();
    if
    (
        nRanks < 1 || boxes.size() != nRanks
     || work.size() != preferred.size() || x.size() != preferred.size()
    )
    {
        FatalErrorInFunction
            << preferred.size() << " items (" << work.size() << " works, "
            << x.size() << " positions) on " << nRanks << " ranks with "
            << boxes.size() << " boxes" << abort(FatalError);
    }

    labelList owner(preferred);
    scalarList load(baseLoad);
    forAll(owner, i)
    {
        if (owner[i] < 0 || owner[i] >= nRanks)
        {
            FatalErrorInFunction
                << "item " << i << " prefers rank " << owner[i] << " of "
                << nRanks << abort(FatalError);
        }
        load[owner[i]] += work[i];
    }

    auto distance2 = [](const boundBox& b, const point& p)
    {
        return magSqr(max(max(b.min() - p, p - b.max()), vector::zero));
    };

    // Each move lowers the sum of the squared loads by 2 w (excess - w):
    // no state comes back, and the moves end
    for (label iter = 0; iter < nRanks*owner.size(); ++iter)
    {
        label r = 0, q = 0;
        for (label k = 1; k < nRanks; ++k)
        {
            if (load[k] > load[r])
            {
                r = k;
            }
            if (load[k] < load[q])
            {
                q = k;
            }
        }
        const scalar excess = load[r] - load[q];

        // The item of rank r nearest rank q's box whose move lowers both
        label best = -1;
        scalar bestD = GREAT;
        forAll(owner, i)
        {
            if
            (
                owner[i] == r && work[i] > 0 && work[i] < excess
            )
            {
                const scalar d = distance2(boxes[q], x[i]);
                if (d < bestD)
                {
                    bestD = d;
                    best = i;
                }
            }
        }
        if (best < 0)
        {
            break;
        }
        owner[best] = q;
        load[r] -= work[best];
        load[q] += work[best];
    }
    return owner;
}


// ************************************************************************* //
