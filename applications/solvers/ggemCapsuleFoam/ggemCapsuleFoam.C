/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Application
    ggemCapsuleFoam

Group
    grpGgemSolvers

Description
    Capsules (cells with an elastic membrane) in steady Stokes flow through
    a device of any geometry, by the General Geometry Ewald-like Method.

    The global problem is the steady Stokes flow on the OpenFOAM mesh,

        \f[
            -\nabla p + \nu \nabla^2 \vec{U} + \vec{\rho}_g = 0,
            \qquad \nabla \cdot \vec{U} = 0,
        \f]

    solved by SIMPLE(C) iterations with the body force \f$\rho_g\f$ from
    fvOptions, warm-started from the previous solution at each time step.

    Without capsules the solver computes the steady background flow and
    stops when it has converged.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fvOptions.H"
#include "stokesControl.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Capsules in steady Stokes flow by the General Geometry"
        " Ewald-like Method (GGEM)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "globalSolve.H"

        if (stokes.converged())
        {
            // Background flow only: the steady solution is reached
            runTime.writeAndEnd();
        }
        else
        {
            runTime.write();
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
