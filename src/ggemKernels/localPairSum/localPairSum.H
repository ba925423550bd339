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
    and the images may be only those within the cut-off of the targets).
    The pairs of real points by symmetric pairs: (i, k) and (k, i) share
    G_l(r) (G_l is even), so each is evaluated once, from the lower of the
    two in the order of the bins (refined, with the real points apart);
    the images and the fixed point forces (sources beyond nTargets) are
    summed one-sided, each target over all of them within the cut-off.
    The result equals the one-sided sum to round-off with 55-65% of its
    kernel evaluations (the suspension boxes of benchmarks/localSum, their
    images 43-63% of the sources).

    The pair loops run over the candidates of each row of bins, masked by
    the cut-off, with the kernel's tables read by vector gathers (omp simd;
    GGEM_PAIR_LOOP_CLONES): 1.8 to 2.7 times faster than the scalar pair
    sum it replaced, whose symmetric image pairs took the mirror of every
    image within the cut-off and whose loops did not vectorise
    (benchmarks/localSum, the suspension boxes of 48 and 195 capsules).

    In parallel a rank may hold only some of the points as sources: those
    within the cut-off of its targets, real or images (its ghosts).  A
    real pair is then evaluated by the rank of its lower point, which holds
    the other; the bins' order is that of their grid and of the points'
    indices, so it is the same on every rank whose sources are binned on
    the same grid.  The ranks' results sum to the whole.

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
//  taken from its lower point in the bins' order): the sum over
//  complementary masks (ranks) is the whole.  With evaluated (x.size()) each target's count of kernel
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
//  gets the result of its mask over all the sources (to round-off: the
//  vector loops' partial sums follow the runs of bins, which depend on
//  the sources held)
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

//- u_l at any targets (wall faces) from the sources in bins with their
//  forces, one-sided: each target the sum over the sources within the
//  cut-off, in the same vector loop (bins refined as for the spreading
//  read fewer candidates beyond the cut-off)
tmp<vectorField> localVelocityAt
(
    const screenedStokeslet& G,
    const pointBins& bins,
    const UList<vector>& sourceForces,
    const UList<point>& targets
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
