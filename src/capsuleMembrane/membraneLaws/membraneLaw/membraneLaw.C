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

#include "membraneLaw.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(membraneLaw, 0);
    defineRunTimeSelectionTable(membraneLaw, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneLaw::membraneLaw(const dictionary& dict)
:
    Es_(dict.get<scalar>("Es"))
{
    if (Es_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Es (surface shear modulus) must be positive, got " << Es_
            << exit(FatalIOError);
    }
}


Foam::membraneLaw::membraneLaw(const scalar Es)
:
    Es_(Es)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::membraneLaw::write(Ostream& os) const
{
    os.writeEntry("law", type());
    os.writeEntry("Es", Es_);
}


// ************************************************************************* //
