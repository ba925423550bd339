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
    Foam::localPairSum

Group
    grpGgemKernels

Description
    The local velocity u_i = sum_j G_l(x_i - y_j).f_j at the first nTargets
    real source points from all sources y_j (the real ones first, then
    periodic images: source j is real point origin[j] moved by a period,
    and the images may be only those within the cut-off of the targets),
    by symmetric pairs: the pair (i, image of
    k by s) and its mirror (k, image of i by -s) share G_l(r) (G_l is even),
    so each is evaluated once, from the lower index; sources beyond
    nTargets (fixed point forces) and a point's own images are summed
    one-sided.  The result equals the one-sided sum to round-off with half
    the kernel evaluations, provided the image set holds the mirror of
    every image within the cut-off of a target (true of
    periodicLattice::shifts).

    In parallel a rank may hold only some of the points as sources: those
    within the cut-off of its targets, real or images (its ghosts).  Each
    pair is then evaluated by the rank of its lower point, which holds the
    other; the ranks' results sum to the whole.

    Plain numerical kernel: no mesh.

SourceFiles
    localPairSum.C

\*---------------------------------------------------------------------------*/

#ifndef localPairSum_H
#define localPairSum_H

#include "screenedStokeslet.H"
#include "pointBins.H"
#include "vectorField.H"
#include "boolList.H"
#include "tmp.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- u_l at the targets x (the first x.size() real sources, in their order)
//  from the sources in bins with their forces; origin[j]: the real source
//  of which source j is an image (j for the real ones).  With
//  a mask only the pairs from the targets i with mine[i] (each pair is
//  taken from its lower index): the sum over complementary masks (ranks)
//  is the whole.  With evaluated (x.size()) each target's count of kernel
//  evaluations is added to it (the work of each target, for balancing it)
tmp<vectorField> localPairSum
(
    const screenedStokeslet& G,
    const pointBins& bins,
    const UList<vector>& sourceForces,
    const labelUList& origin,
    const UList<point>& x,
    const boolUList& mine = boolList(),
    labelUList* evaluated = nullptr
);

//- The same over a part of the points: u_l at nPoints points of which the
//  sources hold some, each with its ghosts.  The first x.size() sources
//  are real points, source i point origin[i] at x[i]; the result, the mask
//  and the counts are indexed by point (nPoints); origin >= nPoints marks
//  a fixed point force, summed one-sided.  A rank whose sources are those
//  within the cut-off of its targets (mine), binned on the grid of all,
//  gets bitwise the result of its mask over all the sources
tmp<vectorField> localPairSum
(
    const screenedStokeslet& G,
    const pointBins& bins,
    const UList<vector>& sourceForces,
    const labelUList& origin,
    const UList<point>& x,
    const label nPoints,
    const boolUList& mine = boolList(),
    labelUList* evaluated = nullptr
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
