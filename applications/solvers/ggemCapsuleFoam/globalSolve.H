// Paper step 2: the global Stokes problem, forced by rho_g (fvOptions) with
// the boundary values u_g = u_wall - u_local, warm-started from the last
// solution and iterated until the residuals meet fvSolution's tolerances

stokes.start();

while (stokes.loop())
{
    #include "UEqn.H"
    #include "pEqn.H"
}

#include "continuityErrs.H"
