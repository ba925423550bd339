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
    Foam::membraneTimeScheme

Group
    grpCapsuleCloud

Description
    Time integration of the membrane points (paper step 3): the points x^n
    and their velocity u^n (and u^(n-1) of the step before) give x^(n+1).
    The velocity is explicit: a scheme sees the velocity of states already
    computed, so that each step costs one global solve.

    Selected by the keyword timeScheme of constant/capsuleProperties
    (default AB2):
    \verbatim
    timeScheme      AB2;    // Euler | AB2
    \endverbatim

SourceFiles
    membraneTimeScheme.C
    membraneTimeSchemeNew.C

\*---------------------------------------------------------------------------*/

#ifndef membraneTimeScheme_H
#define membraneTimeScheme_H

#include "dictionary.H"
#include "pointField.H"
#include "vectorField.H"
#include "tmp.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class membraneTimeScheme Declaration
\*---------------------------------------------------------------------------*/

class membraneTimeScheme
{
public:

    //- Runtime type information
    TypeName("membraneTimeScheme");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            membraneTimeScheme,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the cloud's dictionary
        explicit membraneTimeScheme(const dictionary&)
        {}


    // Selectors

        //- The scheme named by timeScheme in the dictionary (default AB2)
        static autoPtr<membraneTimeScheme> New(const dictionary& dict);


    //- Destructor
    virtual ~membraneTimeScheme() = default;


    // Member Functions

        //- Order of accuracy in the time step
        virtual label order() const = 0;

        //- The points after a step dt from x with the velocity u, given the
        //  velocity u0 of the step before, of length dt0 (nullptr at the
        //  first step, where any scheme starts with Euler)
        virtual tmp<pointField> advance
        (
            const pointField& x,
            const vectorField& u,
            const vectorField* u0,
            const scalar dt,
            const scalar dt0
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
