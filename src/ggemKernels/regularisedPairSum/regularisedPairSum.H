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
    Foam::regularisedPairSum

Group
    grpGgemKernels

Description
    The free-space velocity of regularised point forces,

    \f[
        \vec{u}_i = \sum_j \mathbf{G}_\xi(\vec{y}_i - \vec{y}_j)\cdot\vec{f}_j,
    \f]

    at the first nTargets of the sources y_j (all pairs, no cut-off), by
    symmetric pairs: G_xi is even, so the pair (i, k) and its mirror share
    one evaluation, taken from the lower index; sources beyond nTargets
    (fixed point forces) are summed one-sided.  Half the kernel
    evaluations of the one-sided sum, each from the tables of
    screenedStokeslet; equal to it to round-off.

    Plain numerical kernel: no mesh.

SourceFiles
    regularisedPairSum.C

\*---------------------------------------------------------------------------*/

#ifndef regularisedPairSum_H
#define regularisedPairSum_H

#include "screenedStokeslet.H"
#include "pointField.H"
#include "boolList.H"
#include "tmp.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- u at the first nTargets sources from all sources.  With a mask only the
//  pairs from the targets i with mine[i] (each pair is taken from its lower
//  index): the sum over complementary masks (ranks) is the whole
tmp<vectorField> regularisedPairSum
(
    const screenedStokeslet& G,
    const UList<point>& sources,
    const UList<vector>& sourceForces,
    const label nTargets,
    const boolUList& mine = boolList()
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
