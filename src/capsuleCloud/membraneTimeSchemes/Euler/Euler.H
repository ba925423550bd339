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
    Foam::membraneTimeSchemes::Euler

Group
    grpCapsuleCloud

Description
    Forward Euler, first order: x^(n+1) = x^n + dt u^n.

SourceFiles
    Euler.C

\*---------------------------------------------------------------------------*/

#ifndef membraneTimeSchemes_Euler_H
#define membraneTimeSchemes_Euler_H

#include "membraneTimeScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneTimeSchemes
{

/*---------------------------------------------------------------------------*\
                            Class Euler Declaration
\*---------------------------------------------------------------------------*/

class Euler
:
    public membraneTimeScheme
{
public:

    //- Runtime type information
    TypeName("Euler");


    // Constructors

        //- Construct from the cloud's dictionary
        explicit Euler(const dictionary& dict);


    //- Destructor
    virtual ~Euler() = default;


    // Member Functions

        virtual label order() const
        {
            return 1;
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
