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
    Foam::membraneLaws::Skalak

Group
    grpCapsuleMembrane

Description
    The Skalak membrane of the paper's eq. (8) (Skalak et al. 1973), strain
    hardening, with a separate resistance to area change (red blood cells):

    \f[
        W = \frac{E_s}{4}\left(I_1^2 + 2I_1 - 2I_2 + C I_2^2\right),
        \qquad
        \tau^{\alpha\beta} = \frac{E_s}{J_s}(I_1 + 1)A^{\alpha\beta}
            + E_s J_s (C I_2 - 1)\,a^{\alpha\beta}.
    \f]

    E_s is the surface shear modulus, C the reduced area dilation modulus
    (the areal modulus is K = E_s (1 + 2C); C > -1/2 for K > 0).  Under a
    uniform stretch lambda the isotropic tension is
    E_s [lambda^2 - 1 + C lambda^2 (lambda^4 - 1)].

Usage
    \verbatim
    law     Skalak;
    Es      1;
    C       10;
    \endverbatim

SourceFiles
    Skalak.C

\*---------------------------------------------------------------------------*/

#ifndef membraneLaws_Skalak_H
#define membraneLaws_Skalak_H

#include "membraneLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneLaws
{

/*---------------------------------------------------------------------------*\
                           Class Skalak Declaration
\*---------------------------------------------------------------------------*/

class Skalak
:
    public membraneLaw
{
    // Private Data

        //- Reduced area dilation modulus
        scalar C_;


public:

    //- Runtime type information
    TypeName("Skalak");


    // Constructors

        //- Construct from dictionary (reads C > -1/2)
        explicit Skalak(const dictionary& dict);

        //- Construct from the moduli
        Skalak(const scalar Es, const scalar C);

        //- Clone
        virtual autoPtr<membraneLaw> clone() const
        {
            return autoPtr<membraneLaw>(new Skalak(*this));
        }


    //- Destructor
    virtual ~Skalak() = default;


    // Member Functions

        //- Reduced area dilation modulus
        scalar C() const
        {
            return C_;
        }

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
            return Es_*(1 + 2*C_);
        }

        virtual void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace membraneLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
