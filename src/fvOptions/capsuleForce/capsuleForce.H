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
    Foam::fv::capsuleForce

Group
    grpGgemFvOptions

Description
    The global forcing of the General Geometry Ewald-like Method (paper
    eq. 3): the membrane point forces f_i spread onto the cell centres by
    the screening function g,

    \f[
        \vec{\rho}_g(\vec{x}) = \sum_i \vec{f}_i\, g(\vec{x} - \vec{x}_i),
    \f]

    added to the momentum equation of the global Stokes problem.  The field
    is computed once per time step by the case's capsuleCloud (only within
    the cut-off of the membrane points); this option adds it.

Usage
    In system/fvOptions:
    \verbatim
    capsules
    {
        type            capsuleForce;
    }
    \endverbatim

See also
    Foam::capsuleCloud

SourceFiles
    capsuleForce.C

\*---------------------------------------------------------------------------*/

#ifndef fv_capsuleForce_H
#define fv_capsuleForce_H

#include "fvOption.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
class capsuleCloud;

namespace fv
{

/*---------------------------------------------------------------------------*\
                        Class capsuleForce Declaration
\*---------------------------------------------------------------------------*/

class capsuleForce
:
    public option
{
    // Private Member Functions

        //- The cloud of the mesh (fatal error if there is none)
        const capsuleCloud& cloud() const;

        //- No copy construct
        capsuleForce(const capsuleForce&) = delete;

        //- No copy assignment
        void operator=(const capsuleForce&) = delete;


public:

    //- Runtime type information
    TypeName("capsuleForce");


    // Constructors

        //- Construct from explicit source name and mesh
        capsuleForce
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~capsuleForce() = default;


    // Member Functions

        //- Add rho_g to the incompressible momentum equation
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- Add rho rho_g to the compressible momentum equation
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
