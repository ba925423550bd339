// The step made the membranes unstable: write the state of the previous
// time step (the last good one: its shape, forces and flow, which this
// pass had not yet replaced) in its time directory, with the membranes of
// the function objects, and stop with the diagnostic rather than go on
// into NaN
{
    const scalar failedTime = runTime.value();

    capsules->restoreLastGood();

    runTime.setTime
    (
        runTime.value() - runTime.deltaTValue(),
        runTime.timeIndex() - 1
    );
    runTime.writeNow();
    runTime.functionObjects().execute();

    FatalErrorInFunction
        << "the run went unstable at time " << failedTime << ": "
        << problem.c_str()
        << nl << "    The last good state (time " << runTime.timeName()
        << ") is written; a smaller deltaT, more bending stiffness or a "
        << "spectral filter (filterStrength) may help" << exit(FatalError);
}
