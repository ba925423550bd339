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
    Foam::levelledOwners

Group
    grpCapsuleCloud

Description
    Items of known work w_i, each with a preferred rank (the rank whose box
    holds it), on ranks that already carry loads of their own: every item
    starts on its preferred rank, and while an item of the most loaded rank
    is lighter than that rank's excess over the least loaded one, the one
    of them nearest the lighter rank's box moves there.  Each move of w
    lowers the sum of the squared loads by 2 w (excess - w), so the moves
    end, with the most loaded rank's items all heavier than its excess.
    The ranks keep compact sets: the items moved are those at the boundary,
    and from one call to the next only the items that crossed it or
    levelled the loads change rank (the longest-first split this replaced
    moved about half of a suspension's capsules every step, each move a
    reference state rebuilt).
    Deterministic: the ranks that compute it from the same data agree.
    Distances ignore periods.

    Plain function of its arguments: no mesh, no communication.

SourceFiles
    levelledOwners.C

\*---------------------------------------------------------------------------*/

#ifndef levelledOwners_H
#define levelledOwners_H

#include "scalarList.H"
#include "labelList.H"
#include "pointField.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The rank of each item (at position x[i], preferred rank preferred[i],
//  work work[i]) onto ranks of boxes boxes and own loads baseLoad
labelList levelledOwners
(
    const labelUList& preferred,
    const scalarUList& work,
    const UList<point>& x,
    const UList<boundBox>& boxes,
    const scalarUList& baseLoad
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
