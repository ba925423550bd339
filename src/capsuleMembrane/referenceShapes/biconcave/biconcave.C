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

#include "biconcave.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace referenceShapes
{
    defineTypeNameAndDebug(biconcave, 0);
    addToRunTimeSelectionTable(referenceShape, biconcave, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::referenceShapes::biconcave::biconcave(const dictionary& dict)
:
    R_(readPositive(dict, "radius")),
    c_(dict.getOrDefault<vector>("coeffs", vector(0.2072, 2.0026, -1.1228)))
{}


Foam::referenceShapes::biconcave::biconcave
(
    const scalar R,
    const vector& coeffs
)
:
    R_(R),
    c_(coeffs)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::referenceShapes::biconcave::position
(
    const scalar theta,
    const scalar phi
) const
{
    const scalar s = std::sin(theta);
    const scalar s2 = s*s;
    return R_*vector
    (
        s*std::cos(phi),
        s*std::sin(phi),
        0.5*std::cos(theta)*(c_.x() + c_.y()*s2 + c_.z()*s2*s2)
    );
}


void Foam::referenceShapes::biconcave::write(Ostream& os) const
{
    os.writeEntry("type", typeName);
    os.writeEntry("radius", R_);
    os.writeEntry("coeffs", c_);
}


// ************************************************************************* //
