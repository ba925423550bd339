{
    const scalar elapsed = progressClock.elapsed();
    // The last step (not runTime.run(): it would call the function objects)
    const bool lastStep =
        runTime.value()
     >= runTime.endTime().value() - 0.5*runTime.deltaTValue();
    if (elapsed - lastProgress >= progressInterval || lastStep)
    {
        lastProgress = elapsed;
        const scalar done =
            (runTime.value() - progressStartTime)
           /max(runTime.endTime().value() - progressStartTime, SMALL);
        Info<< "Progress: time " << runTime.timeName() << " of "
            << runTime.endTime().value() << " (" << label(100*done)
            << "%), " << label(elapsed) << " s elapsed";
        if (done > 0 && done < 1)
        {
            Info<< ", about " << label(elapsed*(1 - done)/done) << " s left";
        }
        Info<< nl << endl;
    }
}
