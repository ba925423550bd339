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
    Foam::fv::bodyForceField

Group
    grpGgemFvOptions

Description
    A body force per unit mass given as a volVectorField read from the start
    time directory, added to the momentum equation of U:

    \f[
        -\nabla p + \nu \nabla^2 \vec{U} + \vec{F}(\vec{x}) = 0
    \f]

    Use it for manufactured solutions and for any prescribed, spatially
    varying forcing (e.g. a field written by a script or by setFields).

Usage
    \table
        Property | Description                         | Required | Default
        fields   | the velocity field                  | no       | (U)
        field    | name of the force field [m/s2]      | no       | F
    \endtable

    Example in system/fvOptions (or constant/fvOptions):
    \verbatim
    manufacturedForce
    {
        type            bodyForceField;
        field           F;
    }
    \endverbatim

SourceFiles
    bodyForceField.C

\*---------------------------------------------------------------------------*/

#ifndef fv_bodyForceField_H
#define fv_bodyForceField_H

#include "fvOption.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                       Class bodyForceField Declaration
\*---------------------------------------------------------------------------*/

class bodyForceField
:
    public option
{
    // Private Data

        //- The force per unit mass
        autoPtr<volVectorField> force_;


    // Private Member Functions

        //- Read the coefficients and the force field
        void readCoeffs();

        //- No copy construct
        bodyForceField(const bodyForceField&) = delete;

        //- No copy assignment
        void operator=(const bodyForceField&) = delete;


public:

    //- Runtime type information
    TypeName("bodyForceField");


    // Constructors

        //- Construct from explicit source name and mesh
        bodyForceField
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~bodyForceField() = default;


    // Member Functions

        //- Add the force to the incompressible momentum equation
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- Add rho times the force to the compressible momentum equation
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Read source dictionary
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
