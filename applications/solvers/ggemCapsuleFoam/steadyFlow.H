// Nothing moves (no capsules, or fixed point forces only): the global
// Stokes problem iterated, a time step at a time, until it has converged
if (capsules)
{
    capsules->computeForces();
    capsules->updateGlobalForcing();
}

Info<< "\nStarting time loop\n" << endl;

while (runTime.run())
{
    ++runTime;
    #include "setLogPrecision.H"

    Info<< "Time = " << runTime.timeName() << nl << endl;

    if (!capsules || !capsules->freeSpace())
    {
        #include "globalSolve.H"
    }

    if (stokes.converged())
    {
        runTime.writeAndEnd();
    }

    runTime.write();

    #include "reportProgress.H"
}
