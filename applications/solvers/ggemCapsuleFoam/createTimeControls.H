// Adaptive time step (controlDict): the membranes' stability estimate times
// stabilityFraction, at most maxDeltaT, growing by at most 20% a step
const bool adjustTimeStep =
    runTime.controlDict().getOrDefault<bool>("adjustTimeStep", false);
const scalar maxDeltaT =
    runTime.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT);
const scalar stabilityFraction =
    runTime.controlDict().getOrDefault<scalar>("stabilityFraction", 0.5);

if (adjustTimeStep && (stabilityFraction <= 0 || stabilityFraction > 2 || maxDeltaT <= 0))
{
    FatalIOErrorInFunction(runTime.controlDict())
        << "adjustTimeStep: need 0 < stabilityFraction <= 2 and maxDeltaT > 0,"
        << " got " << stabilityFraction << " and " << maxDeltaT
        << exit(FatalIOError);
}

// The length of the next time step (setDeltaT.H), by which the global
// solve also extrapolates its starting guess
scalar deltaTNext = runTime.deltaTValue();
