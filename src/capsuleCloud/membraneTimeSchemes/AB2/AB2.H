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
    Foam::membraneTimeSchemes::AB2

Group
    grpCapsuleCloud

Description
    Variable-step Adams-Bashforth, second order:

        \f[
            x^{n+1} = x^n + \Delta t \left[ (1 + r/2)\, u^n - (r/2)\, u^{n-1} \right],
            \qquad r = \Delta t/\Delta t_0,
        \f]

    and Euler at the first step (no u^(n-1)).  Stable for lambda dt below
    about 1 on the membrane's relaxation rates lambda (docs/coupling.md).

SourceFiles
    AB2.C

\*---------------------------------------------------------------------------*/

#ifndef membraneTimeSchemes_AB2_H
#define membraneTimeSchemes_AB2_H

#include "membraneTimeScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneTimeSchemes
{

/*---------------------------------------------------------------------------*\
                            Class AB2 Declaration
\*---------------------------------------------------------------------------*/

class AB2
:
    public membraneTimeScheme
{
public:

    //- Runtime type information
    TypeName("AB2");


    // Constructors

        //- Construct from the cloud's dictionary
        explicit AB2(const dictionary& dict);


    //- Destructor
    virtual ~AB2() = default;


    // Member Functions

        virtual label order() const
        {
            return 2;
        }

        virtual tmp<pointField> advance
        (
            const pointField& x,
            const vectorField& u,
            const vectorField* u0,
            const scalar dt,
            const scalar dt0
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace membraneTimeSchemes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
