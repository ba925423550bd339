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

#include "regularisedPairSum.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField> Foam::regularisedPairSum
(
    const screenedStokeslet& G,
    const UList<point>& sources,
    const UList<vector>& sourceForces,
    const label nTargets,
    const boolUList& mine
)
{
    tmp<vectorField> tu(new vectorField(nTargets, Zero));
    vectorField& u = tu.ref();
    const vector u0 = G.regularisedVelocity(Zero, vector::one);
    const label nSources = sources.size();
    for (label i = 0; i < nTargets; ++i)
    {
        if (mine.size() && !mine[i])
        {
            continue;
        }
        const point& xi = sources[i];
        const vector& fi = sourceForces[i];

        // The point's own force: G_xi(0) is isotropic
        vector ui(cmptMultiply(u0, fi));
        for (label k = i + 1; k < nTargets; ++k)
        {
            const vector r(xi - sources[k]);
            G.addRegularisedPair(r, magSqr(r), sourceForces[k], fi, ui, u[k]);
        }
        for (label j = nTargets; j < nSources; ++j)
        {
            ui += G.regularisedVelocity(xi - sources[j], sourceForces[j]);
        }
        u[i] += ui;
    }
    return tu;
}


// ************************************************************************* //
