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
    Foam::membraneLaws::neoHookean

Group
    grpCapsuleMembrane

Description
    The neo-Hookean membrane of the paper's eq. (7), strain hardening in
    shear, softening in area dilation (a thin sheet of incompressible
    rubber-like material):

    \f[
        W = \frac{E_s}{2}\left(I_1 - 1 + \frac{1}{I_2 + 1}\right),
        \qquad
        \tau^{\alpha\beta} = \frac{E_s}{J_s}A^{\alpha\beta}
            - \frac{E_s}{J_s^3}a^{\alpha\beta}.
    \f]

    E_s is the surface shear modulus (G_s; some authors write the law with
    E = 3 G_s, whose capillary number is a third of ours).  Under a uniform
    stretch lambda the isotropic tension is E_s (1 - lambda^-6); the
    small-strain areal modulus is 3 E_s.

Usage
    \verbatim
    law     neoHookean;
    Es      1;
    \endverbatim

SourceFiles
    neoHookean.C

\*---------------------------------------------------------------------------*/

#ifndef membraneLaws_neoHookean_H
#define membraneLaws_neoHookean_H

#include "membraneLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneLaws
{

/*---------------------------------------------------------------------------*\
                         Class neoHookean Declaration
\*---------------------------------------------------------------------------*/

class neoHookean
:
    public membraneLaw
{
public:

    //- Runtime type information
    TypeName("neoHookean");


    // Constructors

        //- Construct from dictionary
        explicit neoHookean(const dictionary& dict);

        //- Construct from the shear modulus
        explicit neoHookean(const scalar Es);

        //- Clone
        virtual autoPtr<membraneLaw> clone() const
        {
            return autoPtr<membraneLaw>(new neoHookean(*this));
        }


    //- Destructor
    virtual ~neoHookean() = default;


    // Member Functions

        virtual scalar W(const scalar I1, const scalar I2) const;

        virtual void tension
        (
            const scalar I1,
            const scalar I2,
            scalar& c1,
            scalar& c2
        ) const;

        virtual scalar arealModulus() const
        {
            return 3*Es_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace membraneLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
