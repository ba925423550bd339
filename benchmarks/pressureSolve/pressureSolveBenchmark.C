/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microfluidic flow
   \\    /   O peration     |
    \\  /    A nd           | OpenFOAM v1912 extension
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM.

Application
    ggemPressureSolveBenchmark

Description
    The cost of one pressure solve on a case's mesh: the reference against
    which the global Stokes solve of ggemCapsuleFoam per time step is
    measured.  Solves laplacian(p) = div(phi) with the case's p solver
    (system/fvSolution, GAMG in the tutorials) from p = 0, for the flux of
    the velocity of the latest time plus a localised perturbation (a
    Gaussian of width 1/2 at the case's 'centre', a capsule's spread
    forcing), to relTol 0.01 (as within a SIMPLE iteration) and to 1e-6,
    repeated, and prints the mean wall time and iterations of each.

Usage
    ggemPressureSolveBenchmark [-centre '(x y z)'] [-repeat n]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "clockValue.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote("Time one pressure solve on the case's mesh");
    argList::addOption("centre", "point", "centre of the perturbation");
    argList::addOption("repeat", "n", "solves per tolerance (default 5)");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const point centre = args.getOrDefault<point>("centre", point::zero);
    const label repeat = args.getOrDefault<label>("repeat", 5);

    runTime.setTime(runTime.times().last(), runTime.times().size() - 1);
    Info<< "Velocity of time " << runTime.timeName() << nl << endl;

    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ),
        mesh
    );
    volScalarField p
    (
        IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ),
        mesh
    );

    // A localised, non-solenoidal perturbation of the size of a capsule
    const volVectorField& C = mesh.C();
    volVectorField Ustar("Ustar", U);
    Ustar.primitiveFieldRef() +=
        vector(1, 0, 0)*exp(-4*magSqr(C.primitiveField() - centre));
    const surfaceScalarField phi("phi", fvc::flux(Ustar));

    const dictionary solverDict(mesh.solverDict("p"));
    Info<< "p solver: " << solverDict.get<word>("solver") << ", "
        << returnReduce(mesh.nCells(), sumOp<label>()) << " cells" << nl << endl;

    for (const scalar relTol : {0.01, 1e-6})
    {
        dictionary dict(solverDict);
        dict.set("relTol", relTol);
        dict.set("tolerance", 0.0);
        dict.set("maxIter", 1000);

        scalar seconds = 0;
        label iterations = 0;
        for (label r = 0; r < repeat; ++r)
        {
            p = dimensionedScalar(p.dimensions(), Zero);
            // unit rAU: only the cost of the solve matters
            fvScalarMatrix pEqn
            (
                fvm::laplacian(dimensionedScalar("rAU", dimTime, 1), p)
             == fvc::div(phi)
            );
            pEqn.setReference(0, 0);

            clockValue clock(true);
            const solverPerformance perf = pEqn.solve(dict);
            seconds += clock.elapsed();
            iterations += perf.nIterations();
        }
        Info<< "pressure solve to relTol " << relTol << ": "
            << seconds/repeat << " s, " << scalar(iterations)/repeat
            << " iterations (mean of " << repeat << ")" << endl;
    }

    Info<< nl << "End" << nl << endl;
    return 0;
}

// ************************************************************************* //
