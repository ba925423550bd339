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

#include "ellipsoid.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace referenceShapes
{
    defineTypeNameAndDebug(ellipsoid, 0);
    addToRunTimeSelectionTable(referenceShape, ellipsoid, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::referenceShapes::ellipsoid::ellipsoid(const dictionary& dict)
:
    axes_(dict.get<vector>("semiAxes"))
{
    if (cmptMin(axes_) <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "semiAxes must be positive, got " << axes_
            << exit(FatalIOError);
    }
}


Foam::referenceShapes::ellipsoid::ellipsoid(const vector& semiAxes)
:
    axes_(semiAxes)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::referenceShapes::ellipsoid::position
(
    const scalar theta,
    const scalar phi
) const
{
    return vector
    (
        axes_.x()*std::sin(theta)*std::cos(phi),
        axes_.y()*std::sin(theta)*std::sin(phi),
        axes_.z()*std::cos(theta)
    );
}


void Foam::referenceShapes::ellipsoid::write(Ostream& os) const
{
    os.writeEntry("type", typeName);
    os.writeEntry("semiAxes", axes_);
}


// ************************************************************************* //
