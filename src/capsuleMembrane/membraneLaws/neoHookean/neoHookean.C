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

#include "neoHookean.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneLaws
{
    defineTypeNameAndDebug(neoHookean, 0);
    addToRunTimeSelectionTable(membraneLaw, neoHookean, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneLaws::neoHookean::neoHookean(const dictionary& dict)
:
    membraneLaw(dict)
{}


Foam::membraneLaws::neoHookean::neoHookean(const scalar Es)
:
    membraneLaw(Es)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::membraneLaws::neoHookean::W
(
    const scalar I1,
    const scalar I2
) const
{
    return 0.5*Es_*(I1 - 1 + 1/(I2 + 1));
}


void Foam::membraneLaws::neoHookean::tension
(
    const scalar I1,
    const scalar I2,
    scalar& c1,
    scalar& c2
) const
{
    const scalar Js = std::sqrt(I2 + 1);
    c1 = Es_/Js;
    c2 = -Es_/(Js*Js*Js);
}


// ************************************************************************* //
