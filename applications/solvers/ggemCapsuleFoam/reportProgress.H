{
    const scalar elapsed = progressClock.elapsed();
    if (elapsed - lastProgress >= progressInterval || !runTime.run())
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
