// Momentum predictor of the Stokes problem: -nu lap(U) = -grad(p) + rho_g

tmp<fvVectorMatrix> tUEqn
(
    -fvm::laplacian(nu, U)
 ==
    fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

fvOptions.constrain(UEqn);

if (stokes.momentumPredictor())
{
    stokes.store(solve(UEqn == -fvc::grad(p)));

    fvOptions.correct(U);
}
