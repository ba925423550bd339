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

#include "AB2.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneTimeSchemes
{
    defineTypeNameAndDebug(AB2, 0);
    addToRunTimeSelectionTable(membraneTimeScheme, AB2, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneTimeSchemes::AB2::AB2(const dictionary& dict)
:
    membraneTimeScheme(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::pointField> Foam::membraneTimeSchemes::AB2::advance
(
    const pointField& x,
    const vectorField& u,
    const vectorField* u0,
    const scalar dt,
    const scalar dt0
) const
{
    tmp<pointField> tx(new pointField(x));
    if (u0)
    {
        const scalar r = dt/dt0;
        tx.ref() += dt*((1 + 0.5*r)*u - (0.5*r)*(*u0));
    }
    else
    {
        tx.ref() += dt*u;
    }
    return tx;
}


// ************************************************************************* //
