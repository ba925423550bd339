Info<< "Reading transportProperties\n" << endl;

IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

// Viscosity of the Stokes problem; with unit density the pressure and the
// forces are per unit mass, as in OpenFOAM's incompressible solvers
dimensionedScalar nu("nu", dimViscosity, transportProperties);

if (nu.value() <= 0)
{
    FatalIOErrorInFunction(transportProperties)
        << "nu must be positive, got " << nu.value() << exit(FatalIOError);
}

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

#include "createPhi.H"

stokesControl stokes(U, p);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, stokes.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

// The capsules, when the case has an active constant/capsuleProperties
autoPtr<capsuleCloud> capsules(capsuleCloud::New(U, nu));

#include "createFvOptions.H"

// The capsules' forcing must reach the momentum equation
if (capsules)
{
    capsules->checkForcing();
}
