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

#include "Euler.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneTimeSchemes
{
    defineTypeNameAndDebug(Euler, 0);
    addToRunTimeSelectionTable(membraneTimeScheme, Euler, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneTimeSchemes::Euler::Euler(const dictionary& dict)
:
    membraneTimeScheme(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::pointField> Foam::membraneTimeSchemes::Euler::advance
(
    const pointField& x,
    const vectorField& u,
    const vectorField* u0,
    const scalar dt,
    const scalar dt0
) const
{
    return tmp<pointField>(new pointField(x + dt*u));
}


// ************************************************************************* //
