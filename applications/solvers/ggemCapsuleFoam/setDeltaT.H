// The length deltaTNext of the next step from the membranes' current
// stability estimate (their shapes change it), shortened to land on the
// next write time; the global solve extrapolates its starting guess by it,
// and the next pass sets it.  The write times are taken as multiples of
// writeInterval from t = 0, not from the start time as OpenFOAM's own
// adjustment does, so that a restarted run takes the same steps to the
// last bit.  After the last step there is no next one: deltaT is kept.
deltaTNext = runTime.deltaTValue();
if
(
    adjustTimeStep
 && runTime.value() < runTime.endTime().value() - 0.5*runTime.deltaTValue()
)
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

    deltaTNext = dt;
    Info<< "deltaT = " << deltaTNext << " (stability estimate "
        << dtStable << ")" << endl;
}
