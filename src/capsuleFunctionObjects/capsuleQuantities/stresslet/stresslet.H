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
    Foam::capsuleQuantities::stresslet

Group
    grpCapsuleFunctionObjects

Description
    The stresslet of a capsule (Batchelor 1970; Ramanujan & Pozrikidis
    1998 for an inside of viscosity lambda eta): with f the force density
    that the membrane exerts on the fluid and u the membrane velocity,

        \f[
            S = -\int \mathrm{dev}\,\mathrm{symm}
                \left[ (\vec{x} - \vec{x}_c)\, \vec{f} \right] dA
              - \eta (1 - \lambda) \int (\vec{u}\hat{n} + \hat{n}\vec{u})\, dA,
        \f]

    by the membrane's quadrature (its point forces; the second term only
    where lambda != 1).  As lambda goes to infinity with no load the
    second term alone gives the rigid sphere's value below.  A dilute suspension
    of n capsules per volume adds n <S> to the stress.  As Ca -> 0 the
    capsule is a rigid sphere: S = (20/3) pi eta a^3 E, with E the rate of
    strain; in simple shear gammaDot, S_xy = (10/3) pi eta a^3 gammaDot.

    Columns Sxx Sxy Sxz Syy Syz Szz, in the case's units (force length).

SourceFiles
    stresslet.C

\*---------------------------------------------------------------------------*/

#ifndef capsuleQuantities_stresslet_H
#define capsuleQuantities_stresslet_H

#include "capsuleQuantity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace capsuleQuantities
{

/*---------------------------------------------------------------------------*\
                          Class stresslet Declaration
\*---------------------------------------------------------------------------*/

class stresslet
:
    public capsuleQuantity
{
public:

    //- Runtime type information
    TypeName("stresslet");


    // Constructors

        //- Construct from the function object's dictionary
        explicit stresslet(const dictionary& dict);


    //- Destructor
    virtual ~stresslet() = default;


    // Member Functions

        virtual wordList columns() const;

        virtual void values
        (
            const capsuleCloud& cloud,
            const capsule& c,
            DynamicList<scalar>& row
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace capsuleQuantities
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
