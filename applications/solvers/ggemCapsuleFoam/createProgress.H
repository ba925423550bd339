// Wall-clock progress reports, every progressInterval seconds
clockValue progressClock(true);
scalar lastProgress = 0;
const scalar progressInterval =
    runTime.controlDict().getOrDefault<scalar>("progressInterval", 10);
const scalar progressStartTime = runTime.value();
