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
    Foam::referenceShape

Group
    grpCapsuleMembrane

Description
    Abstract base of the stress-free (reference) shapes of a capsule,
    parametrised by colatitude theta and longitude phi and centred at the
    origin: x = X(theta, phi).  The membrane represents X by its spherical
    harmonic projection of degree < N, so a shape only needs to be smooth.
    The laws never see the shape: they act on the reference metric and
    curvature computed from it.

    Selected at run time by 'type' in the referenceShape dictionary; every
    shape defines its length scale a (radius()) for the capillary number.

SourceFiles
    referenceShape.C
    referenceShapeNew.C

\*---------------------------------------------------------------------------*/

#ifndef referenceShape_H
#define referenceShape_H

#include "dictionary.H"
#include "vector.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class referenceShape Declaration
\*---------------------------------------------------------------------------*/

class referenceShape
{
public:

    //- Runtime type information
    TypeName("referenceShape");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            referenceShape,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Default construct
        referenceShape() = default;

        //- Clone
        virtual autoPtr<referenceShape> clone() const = 0;


    // Selectors

        //- Select by 'type' in dict
        static autoPtr<referenceShape> New(const dictionary& dict);


    //- Destructor
    virtual ~referenceShape() = default;


    // Member Functions

        //- The point of colatitude theta and longitude phi
        virtual vector position(const scalar theta, const scalar phi) const = 0;

        //- The length scale a (the radius of the capillary number)
        virtual scalar radius() const = 0;

        //- Write the coefficients
        virtual void write(Ostream& os) const = 0;


    // Helpers for the derived shapes

        //- Read a strictly positive length
        static scalar readPositive(const dictionary& dict, const word& key);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
