/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Function
    Foam::balancedOwners

Description
    Items of known work w_i shared between P ranks so that the ranks' loads
    are close: the items by decreasing work (index order among equals),
    each given to the rank with the least load so far, the fewest items
    among equal loads, the lowest rank among those (Graham's longest
    processing time first).  The largest load is at most 4/3 of the best
    possible, and the loads differ by at most the largest w_i.  Equal
    works give item i to rank i mod P.  The ranks may start with loads of
    their own (work that is not the items'), which the items then level.  Deterministic: the ranks that
    compute it from the same works agree.

    Plain function of its arguments: no mesh, no communication.

SourceFiles
    balancedOwners.C

\*---------------------------------------------------------------------------*/

#ifndef balancedOwners_H
#define balancedOwners_H

#include "scalarList.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The rank (0 to nRanks - 1) of each item of the given work
labelList balancedOwners(const scalarUList& work, const label nRanks);

//- The same onto ranks that already carry the loads baseLoad (work that
//  is not the items', one per rank)
labelList balancedOwners
(
    const scalarUList& work,
    const scalarUList& baseLoad
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
