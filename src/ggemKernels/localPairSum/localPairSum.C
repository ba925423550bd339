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
    forAll(x, s)
    {
        // Point i, at source s: its own images and the fixed forces
        // one-sided, the pairs from the lower point index
        const label i = origin[s];
        if (mine.size() && !mine[i])
        {
            continue;
        }
        const vector& fi = sourceForces[s];
        vector ui(Zero);
        label n = 0;
        bins.forNeighbours
        (
            x[s],
            G.cutoff(),
            [&](const label j, const vector& r, const scalar r2)
            {
                const label k = origin[j];
                if (k == i || k >= nPoints)
                {
                    ui += G.localVelocity(r, sourceForces[j]);
                    ++n;
                }
                else if (k > i)
                {
                    G.addLocalPair(r, r2, sourceForces[j], fi, ui, u[k]);
                    ++n;
                }
            }
        );
        u[i] += ui;
        if (evaluated)
        {
            (*evaluated)[i] += n;
        }
    }
    return tu;
}


// ************************************************************************* //
