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
    Foam::referenceShapes::biconcave

Group
    grpCapsuleMembrane

Description
    The biconcave discocyte of a resting red blood cell (Evans & Fung 1972),
    axisymmetric about z, of equatorial radius R:

    \f[
        \vec{X} = R\left(\sin t\cos p,\; \sin t\sin p,\;
        \tfrac{1}{2}\cos t\,(c_0 + c_2\sin^2 t + c_4\sin^4 t)\right),
    \f]

    c0 = 0.2072, c2 = 2.0026, c4 = -1.1228 by default (for R = 3.91 um:
    thickness 2.8 um at the rim, 0.8 um at the centre).  Its length scale
    is R.

Usage
    \verbatim
    referenceShape
    {
        type        biconcave;
        radius      1;
        coeffs      (0.2072 2.0026 -1.1228);  // optional
    }
    \endverbatim

SourceFiles
    biconcave.C

\*---------------------------------------------------------------------------*/

#ifndef referenceShapes_biconcave_H
#define referenceShapes_biconcave_H

#include "referenceShape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace referenceShapes
{

/*---------------------------------------------------------------------------*\
                           Class biconcave Declaration
\*---------------------------------------------------------------------------*/

class biconcave
:
    public referenceShape
{
    // Private Data

        //- Equatorial radius
        scalar R_;

        //- Thickness polynomial c0, c2, c4
        vector c_;


public:

    //- Runtime type information
    TypeName("biconcave");


    // Constructors

        explicit biconcave(const dictionary& dict);

        biconcave(const scalar R, const vector& coeffs);

        virtual autoPtr<referenceShape> clone() const
        {
            return autoPtr<referenceShape>(new biconcave(*this));
        }


    //- Destructor
    virtual ~biconcave() = default;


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
