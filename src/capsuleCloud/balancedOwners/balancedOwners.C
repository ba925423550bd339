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

#include "balancedOwners.H"
#include "ListOps.H"
#include "error.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::labelList Foam::balancedOwners
(
    const scalarUList& work,
    const label nRanks
)
{
    if (nRanks < 1)
    {
        FatalErrorInFunction
            << "items shared between " << nRanks << " ranks"
            << abort(FatalError);
    }
    return balancedOwners(work, scalarList(nRanks, Zero));
}


Foam::labelList Foam::balancedOwners
(
    const scalarUList& work,
    const scalarUList& baseLoad
)
{
    const label nRanks = baseLoad.size();
    if (nRanks < 1)
    {
        FatalErrorInFunction
            << "items shared between " << nRanks << " ranks"
            << abort(FatalError);
    }

    // Decreasing work; a stable sort keeps the index order among equals
    labelList order;
    sortedOrder(work, order, UList<scalar>::greater(work));

    labelList owner(work.size(), 0);
    scalarList load(baseLoad);
    labelList count(nRanks, 0);
    for (const label i : order)
    {
        label r = 0;
        for (label q = 1; q < nRanks; ++q)
        {
            if
            (
                load[q] < load[r]
             || (load[q] == load[r] && count[q] < count[r])
            )
            {
                r = q;
            }
        }
        owner[i] = r;
        load[r] += work[i];
        ++count[r];
    }
    return owner;
}


// ************************************************************************* //
