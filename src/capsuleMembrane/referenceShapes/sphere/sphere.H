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
    Foam::referenceShapes::sphere

Group
    grpCapsuleMembrane

Description
    A sphere of radius R: X = R (sin t cos p, sin t sin p, cos t).

Usage
    \verbatim
    referenceShape
    {
        type        sphere;
        radius      1;
    }
    \endverbatim

SourceFiles
    sphere.C

\*---------------------------------------------------------------------------*/

#ifndef referenceShapes_sphere_H
#define referenceShapes_sphere_H

#include "referenceShape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace referenceShapes
{

/*---------------------------------------------------------------------------*\
                           Class sphere Declaration
\*---------------------------------------------------------------------------*/

class sphere
:
    public referenceShape
{
    // Private Data

        scalar R_;


public:

    //- Runtime type information
    TypeName("sphere");


    // Constructors

        explicit sphere(const dictionary& dict);

        explicit sphere(const scalar R);

        virtual autoPtr<referenceShape> clone() const
        {
            return autoPtr<referenceShape>(new sphere(*this));
        }


    //- Destructor
    virtual ~sphere() = default;


    // Member Functions

        virtual vector position(const scalar theta, const scalar phi) const;

        virtual scalar radius() const
        {
            return R_;
        }

        virtual void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace referenceShapes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
