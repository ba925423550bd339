// The step made the membranes unstable: write the state of the previous
// time step (the last good one) in its time directory and stop with the
// diagnostic, rather than go on into NaN
{
    const scalar failedTime = runTime.value();

    capsules->restoreLastGood();
    U = Ulast;
    p = plast;

    runTime.setTime(runTime.value() - runTime.deltaTValue(), runTime.timeIndex() - 1);
    runTime.writeNow();

    FatalErrorInFunction
        << "the run went unstable at time " << failedTime << ": "
        << problem.c_str()
        << nl << "    The last good state (time " << runTime.timeName()
        << ") is written; a smaller deltaT, more bending stiffness or a "
        << "spectral filter (filterStrength) may help" << exit(FatalError);
}
