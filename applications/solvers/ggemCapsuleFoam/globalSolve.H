// Paper step 2: the global Stokes problem, forced by rho_g (fvOptions) with
// the boundary values u_g = u_wall - u_local, warm-started from the last
// solution (extrapolated by the step to the next state) and iterated until
// the velocity meets SIMPLE/tolerance
stokes.start(deltaTNext);

while (stokes.loop())
{
    #include "UEqn.H"
    #include "pEqn.H"
}

#include "continuityErrs.H"
