/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Class
    Foam::referenceShapes::ellipsoid

Group
    grpCapsuleMembrane

Description
    An ellipsoid with semi-axes (A, B, C) along x, y and z:
    X = (A sin t cos p, B sin t sin p, C cos t), e.g. a prolate spheroid
    (A = B < C).  Its length scale is the radius of the sphere of equal
    volume, (A B C)^(1/3).

Usage
    \verbatim
    referenceShape
    {
        type        ellipsoid;
        semiAxes    (1 1 2);
    }
    \endverbatim

SourceFiles
    ellipsoid.C

\*---------------------------------------------------------------------------*/

#ifndef referenceShapes_ellipsoid_H
#define referenceShapes_ellipsoid_H

#include "referenceShape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace referenceShapes
{

/*---------------------------------------------------------------------------*\
                           Class ellipsoid Declaration
\*---------------------------------------------------------------------------*/

class ellipsoid
:
    public referenceShape
{
    // Private Data

        //- Semi-axes along x, y, z
        vector axes_;


public:

    //- Runtime type information
    TypeName("ellipsoid");


    // Constructors

        explicit ellipsoid(const dictionary& dict);

        explicit ellipsoid(const vector& semiAxes);

        virtual autoPtr<referenceShape> clone() const
        {
            return autoPtr<referenceShape>(new ellipsoid(*this));
        }


    //- Destructor
    virtual ~ellipsoid() = default;


    // Member Functions

        virtual vector position(const scalar theta, const scalar phi) const;

        virtual scalar radius() const
        {
            return std::cbrt(axes_.x()*axes_.y()*axes_.z());
        }

        virtual void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace referenceShapes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
