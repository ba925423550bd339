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
    Foam::functionObjects::suspensionStress

Group
    grpCapsuleFunctionObjects

Description
    The particle stress of the capsules in a sheared volume V (Batchelor
    1970): Sigma_p = (1/V) sum_k S_k with each capsule's stresslet S_k
    (capsuleQuantities::stresslet), and from it, in the shear plane of
    capsuleProperties (flow direction 1, gradient 2, vorticity 3) at shear
    rate gammaDot and viscosity eta,

        relative viscosity      eta_r = 1 + Sigma_12/(eta gammaDot)
        normal stress diffs     N1 = Sigma_11 - Sigma_22,
                                N2 = Sigma_22 - Sigma_33,

    with the volume fraction phi = sum_k V_k/V.  One row per time step in
    postProcessing/<name>/<startTime>/suspensionStress.dat.  For one capsule
    in unbounded shear (eta_r - 1)/phi is its intrinsic viscosity, 5/2 for a
    rigid sphere (Einstein), the limit Ca -> 0.

Usage
    \verbatim
    suspensionStress
    {
        type            suspensionStress;
        libs            ("libcapsuleFunctionObjects.so");
        shearRate       1;          // gammaDot
        volume          512;        // V (default: the mesh's volume)
    }
    \endverbatim

SourceFiles
    suspensionStress.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_suspensionStress_H
#define functionObjects_suspensionStress_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class suspensionStress Declaration
\*---------------------------------------------------------------------------*/

class suspensionStress
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- Shear rate gammaDot
        scalar shearRate_;

        //- Volume V (<= 0: the mesh's)
        scalar volume_;

        //- Time index of the last row written (-1: none)
        label lastIndex_;


public:

    //- Runtime type information
    TypeName("suspensionStress");


    // Constructors

        //- Construct from Time and dictionary
        suspensionStress
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        //- No copy construct
        suspensionStress(const suspensionStress&) = delete;


    //- Destructor
    virtual ~suspensionStress() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Write the row of the current time (once per time index)
        virtual bool execute();

        //- Nothing more to write
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
