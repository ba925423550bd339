// The time step of the next step from the membranes' current stability
// estimate (their shapes change it), shortened to land on the next write
// time.  The write times are taken as multiples of writeInterval from
// t = 0, not from the start time as OpenFOAM's own adjustment does, so
// that a restarted run takes the same steps to the last bit.
if (adjustTimeStep && capsules && capsules->moving())
{
    const scalar dtStable = capsules->stableTimeStep();
    scalar dt =
        min
        (
            min(stabilityFraction*dtStable, maxDeltaT),
            1.2*runTime.deltaTValue()
        );

    const scalar writeInterval =
        runTime.controlDict().get<scalar>("writeInterval");
    if
    (
        runTime.controlDict().get<word>("writeControl") == "adjustableRunTime"
     && writeInterval > 0
    )
    {
        const scalar t = runTime.value();
        const scalar nextWrite =
            writeInterval*std::floor(t/writeInterval + 1 + 1e-9);
        const scalar toWrite = nextWrite - t;
        const scalar nSteps = std::ceil(toWrite/dt - 1e-9);
        dt = toWrite/max(nSteps, scalar(1));
    }

    runTime.setDeltaT(dt, false);
    Info<< "deltaT = " << runTime.deltaTValue() << " (stability estimate "
        << dtStable << ")" << endl;
}
