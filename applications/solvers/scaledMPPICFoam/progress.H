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
    against end time, parcels, Courant number, wall time and time left.
    Starts with "Progress:" so that it can be filtered from the log.

\*---------------------------------------------------------------------------*/

{
    const scalar wall = runClock.elapsedTime();
    const scalar done = runTime.value() - startTime;
    const scalar todo = runTime.endTime().value() - runTime.value();
    const scalar left = (done > 0) ? wall*todo/done : 0;

    Info<< "Progress: t = " << runTime.timeName()
        << " / " << runTime.endTime().value()
        << " s (" << label(100*done/max(done + todo, SMALL) + 0.5) << "%)"
        << ", parcels " << returnReduce(kinematicCloud.size(), sumOp<label>())
        << ", Co max " << CoNum
        << ", wall " << label(wall) << " s"
        << ", left " << label(left) << " s" << nl << endl;
}

// ************************************************************************* //
