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

#include "Skalak.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneLaws
{
    defineTypeNameAndDebug(Skalak, 0);
    addToRunTimeSelectionTable(membraneLaw, Skalak, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneLaws::Skalak::Skalak(const dictionary& dict)
:
    membraneLaw(dict),
    C_(dict.get<scalar>("C"))
{
    if (C_ <= -0.5)
    {
        FatalIOErrorInFunction(dict)
            << "C (reduced area dilation modulus of the Skalak law) must be "
            << "above -1/2 (areal modulus Es (1 + 2C) > 0), got " << C_
            << exit(FatalIOError);
    }
}


Foam::membraneLaws::Skalak::Skalak(const scalar Es, const scalar C)
:
    membraneLaw(Es),
    C_(C)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::membraneLaws::Skalak::W
(
    const scalar I1,
    const scalar I2
) const
{
    return 0.25*Es_*(I1*I1 + 2*I1 - 2*I2 + C_*I2*I2);
}


void Foam::membraneLaws::Skalak::tension
(
    const scalar I1,
    const scalar I2,
    scalar& c1,
    scalar& c2
) const
{
    const scalar Js = std::sqrt(I2 + 1);
    c1 = Es_*(I1 + 1)/Js;
    c2 = Es_*Js*(C_*I2 - 1);
}


void Foam::membraneLaws::Skalak::write(Ostream& os) const
{
    membraneLaw::write(os);
    os.writeEntry("C", C_);
}


// ************************************************************************* //
