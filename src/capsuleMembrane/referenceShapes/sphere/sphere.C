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

#include "sphere.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace referenceShapes
{
    defineTypeNameAndDebug(sphere, 0);
    addToRunTimeSelectionTable(referenceShape, sphere, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::referenceShapes::sphere::sphere(const dictionary& dict)
:
    R_(readPositive(dict, "radius"))
{}


Foam::referenceShapes::sphere::sphere(const scalar R)
:
    R_(R)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::referenceShapes::sphere::position
(
    const scalar theta,
    const scalar phi
) const
{
    return R_*vector
    (
        std::sin(theta)*std::cos(phi),
        std::sin(theta)*std::sin(phi),
        std::cos(theta)
    );
}


void Foam::referenceShapes::sphere::write(Ostream& os) const
{
    os.writeEntry("type", typeName);
    os.writeEntry("radius", R_);
}


// ************************************************************************* //
