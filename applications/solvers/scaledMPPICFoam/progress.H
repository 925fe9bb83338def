/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | scaledMPPICFoam: scaled MP-PIC for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of scaledMPPICFoam, built on OpenFOAM.

    scaledMPPICFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version. See the file LICENSE.

Description
    One line a step that a person can follow on a long run: simulated time
    against end time, parcels, bed height, Courant number, wall time and
    time left.
    Starts with "Progress:" so that it can be filtered from the log.

\*---------------------------------------------------------------------------*/

{
    // Bed height: the highest cell centre with eps_s > 0.1, above the
    // lowest point of the mesh (meshBottom), along up = -g/|g|
    scalar bedTop = -GREAT;
    forAll(alphac, celli)
    {
        if (alphac[celli] < 0.9)
        {
            bedTop = max(bedTop, mesh.C()[celli] & up);
        }
    }
    reduce(bedTop, maxOp<scalar>());
    const scalar bedHeight =
        (bedTop > -GREAT) ? bedTop - meshBottom : 0;

    // stopAt writeNow (a controlDict edit or the stopAtWriteNow signal)
    // moves Time's end time out of reach: then against the one it had
    const bool toEndTime = (runTime.stopAt() == Time::saEndTime);
    if (toEndTime)
    {
        endTime = runTime.endTime().value();
    }
    const scalar wall = runClock.elapsedTime();
    const scalar done = runTime.value() - startTime;
    const scalar todo = max(endTime - runTime.value(), 0);
    const scalar left = (done > 0) ? wall*todo/done : 0;

    Info<< "Progress: t = " << runTime.timeName()
        << " / " << endTime
        << " s (" << label(100*done/max(done + todo, SMALL) + 0.5) << "%)"
        << ", parcels " << returnReduce(kinematicCloud.size(), sumOp<label>())
        << ", bed " << bedHeight << " m"
        << ", Co max " << CoNum
        << ", wall " << label(wall) << " s";
    if (toEndTime)
    {
        Info<< ", left " << label(left) << " s" << nl << endl;
    }
    else
    {
        Info<< ", stopping: this time is written" << nl << endl;
    }
}

// ************************************************************************* //
