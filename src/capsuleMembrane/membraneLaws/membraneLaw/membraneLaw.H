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
    Foam::membraneLaw

Group
    grpCapsuleMembrane

Description
    Abstract base of the two-dimensional hyperelastic membrane laws
    W(I1, I2) (strain energy per unit reference area), with the invariants
    of the surface Cauchy-Green tensor (paper section 2.2)

    \f[
        I_1 = A^{\alpha\beta} a_{\alpha\beta} - 2,\qquad
        I_2 = |A^{\alpha\beta}|\,|a_{\alpha\beta}| - 1 = J_s^2 - 1,
    \f]

    and the Cauchy tension of eq. (9)

    \f[
        \tau^{\alpha\beta} = \frac{2}{J_s}\frac{\partial W}{\partial I_1}
            A^{\alpha\beta} + 2 J_s \frac{\partial W}{\partial I_2}
            a^{\alpha\beta}
        = c_1 A^{\alpha\beta} + c_2 a^{\alpha\beta}.
    \f]

    A law returns W and the two coefficients (c1, c2) point by point; the
    membrane assembles the tension.  Selected at run time by 'law' in the
    capsule's dictionary; every law reads the surface shear modulus Es.

SourceFiles
    membraneLaw.C
    membraneLawNew.C

\*---------------------------------------------------------------------------*/

#ifndef membraneLaw_H
#define membraneLaw_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class membraneLaw Declaration
\*---------------------------------------------------------------------------*/

class membraneLaw
{
protected:

    // Protected Data

        //- Surface shear modulus
        scalar Es_;


public:

    //- Runtime type information
    TypeName("membraneLaw");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            membraneLaw,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from dictionary (reads Es > 0)
        explicit membraneLaw(const dictionary& dict);

        //- Construct from the shear modulus
        explicit membraneLaw(const scalar Es);

        //- Clone
        virtual autoPtr<membraneLaw> clone() const = 0;


    // Selectors

        //- Select the law named by 'law' in dict
        static autoPtr<membraneLaw> New(const dictionary& dict);


    //- Destructor
    virtual ~membraneLaw() = default;


    // Member Functions

        //- Surface shear modulus
        scalar Es() const
        {
            return Es_;
        }

        //- Strain energy per unit reference area
        virtual scalar W(const scalar I1, const scalar I2) const = 0;

        //- Tension coefficients: tau = c1 A^ab + c2 a^ab
        virtual void tension
        (
            const scalar I1,
            const scalar I2,
            scalar& c1,
            scalar& c2
        ) const = 0;

        //- Area dilation modulus in the reference state (K = dT/dln A)
        virtual scalar arealModulus() const = 0;

        //- Write the coefficients
        virtual void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
