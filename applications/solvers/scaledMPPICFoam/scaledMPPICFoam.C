/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | scaledMPPICFoam: scaled MP-PIC for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2013-2014 OpenFOAM Foundation
-------------------------------------------------------------------------------
License
    This file is part of scaledMPPICFoam, built on OpenFOAM.

    scaledMPPICFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version. See the file LICENSE.

    It follows OpenFOAM's MPPICFoam solver
    (applications/solvers/lagrangian/DPMFoam/MPPICFoam), whose notice is
    kept above.

Application
    scaledMPPICFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for an incompressible gas and one kinematic MP-PIC
    parcel cloud, with the volume fraction of the parcels in the gas
    equations (four-way coupled MP-PIC, as OpenFOAM's MPPICFoam).

    The cloud is basicScaledMPPICCloud (libscaledMPPIC): the packing models
    divide the inter-particle stress on a parcel by k^m, k = n_p^(1/3), as
    the constant/cloudProperties scaling model says (paper Eq. 35, 43).

    The gas is laminar unless constant/turbulenceProperties says otherwise.

    Beyond MPPICFoam: the gas sees the solids fraction of the cloud's
    solidsFraction model; a restart keeps the gas fraction of the parcels
    it reads as the old-time value of its first step; a time folder that a
    killed run left half-written is moved aside before the next run reads
    its times (writeInProgress: the flag is set from the start of a write
    time's step, before the cloud writes its uniform/ state there). Run control and
    diagnostics are function objects (libscaledMPPICFunctionObjects:
    divergenceGuard, bedMonitor) under functions in system/controlDict.
    With adjustTimeStep yes the step follows the gas and parcel Courant
    numbers and the packing model's limit (cloudTimeStep). The last step
    is always written, whatever the step and the start time.

Usage
    scaledMPPICFoam [-cloud name] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "basicScaledMPPICCloud.H"
#include "gasCourantNumber.H"
#include "writeInProgress.H"
#include "cloudTimeStep.H"
#include "checkTimeControls.H"
#include "gasRunaway.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- runTime.write(), false if a write time failed to write: OpenFOAM's own
//  stream error (the file and the operation) is printed, and the solver
//  then says what it means for the run
bool writeOrSay(Foam::Time& runTime)
{
    using namespace Foam;
    const bool ioThrows = FatalIOError.throwExceptions(true);
    const bool throws = FatalError.throwExceptions(true);
    bool written = false;
    try
    {
        written = runTime.write();      // false too between write times
    }
    catch (const Foam::error& err)
    {
        Serr<< nl << "--> " << err.message().c_str() << nl << endl;
        written = false;
    }
    FatalIOError.throwExceptions(ioThrows);
    FatalError.throwExceptions(throws);
    return written || !runTime.writeTime();
}


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for an incompressible gas and a scaled MP-PIC"
        " kinematic parcel cloud (scaledMPPICFoam)."
    );
    argList::addOption
    (
        "cloud",
        "name",
        "Cloud name (default: kinematicCloud)"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"

    // A time folder whose writing a killed run cut off is moved aside, so
    // that startFrom latestTime restarts from the last complete one
    writeInProgress::recover(args);

    // deltaT and writeInterval before Time divides by them
    checkTimeControls(args);

    #include "createTime.H"
    checkTimeControls(runTime);
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    // The guard was a controlDict entry of the solver; it is a function
    // object now
    if (runTime.controlDict().isDict("divergenceGuard"))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "The divergenceGuard dictionary at the top of "
            << runTime.controlDict().name() << " is no longer read: make"
            << " it a function object, functions { divergenceGuard { type"
            << " divergenceGuard; libs (\"libscaledMPPICFunctionObjects.so\");"
            << " <its entries> } }" << exit(FatalIOError);
    }

    // Marks the writes in progress
    writeInProgress writes(runTime);

    // The step: fixed, or adapted to the gas, the parcels and the packing
    cloudTimeStep<basicScaledMPPICCloud> timeStep(runTime, kinematicCloud, phic);

    // On a restart the cloud holds parcels already: keep the gas volume
    // fraction they give as the old-time value of the first step (the
    // stock solver's first step sees ddt(alpha) = 0, so a restarted run
    // would not continue the one it restarts). A run from an empty cloud
    // keeps the stock behaviour: its bed is injected in the first step.
    if (returnReduce(kinematicCloud.size(), sumOp<label>()) > 0)
    {
        alphac.oldTime();
    }

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        // The previous write time, function objects included, is complete
        writes.done();

        #include "gasCourantNo.H"

        // A gas solution that ran away ends here, guard or not, before the
        // cloud tracks through it (the guard, run by runTime.run(), stops
        // such runs earlier with its diagnosis)
        stopRunawayGas(runTime, CoNum, Uc, p);

        timeStep.update(CoNum);

        // The last step is a write time. OpenFOAM writes on the interval
        // counted from the start time, and a run stops within half a step
        // of its end: a fixed step that does not divide the interval, or a
        // restart from a time off the interval's grid, would end between
        // writes with the last state and averages unwritten. stopAt
        // writeNow makes the step a write time; stopAt endTime again after
        // it keeps the end where controlDict puts it (the run ends at the
        // same step, and the guard's verdict is that it reached its end)
        const scalar dt = runTime.deltaTValue();
        const bool lastStep =
            runTime.stopAt() == Time::saEndTime
         && runTime.value() + dt >= runTime.endTime().value() - 0.5*dt;
        if (lastStep)
        {
            runTime.stopAt(Time::saWriteNow);
        }

        ++runTime;

        if (lastStep)
        {
            runTime.stopAt(Time::saEndTime);
        }

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // Flagged from the step's start: the cloud writes its uniform/
        // state into a write time's folder while it evolves, before the
        // fields are written (a run killed then left a folder without
        // fields, from which a restart failed)
        writes.start();

        gasTransport.correct();
        muc = rhoc*gasTransport.nu();

        Info<< "Evolving " << kinematicCloud.name() << endl;
        kinematicCloud.evolve();

        // The gas volume fraction, bounded by the packing limit
        alphac = max(1.0 - kinematicCloud.solidsFraction(), alphacMin);
        alphac.correctBoundaryConditions();
        alphacf = fvc::interpolate(alphac);
        alphaPhic = alphacf*phic;

        // The parcels' momentum source: implicit part in the matrix, the
        // explicit part as a cell force added to the flux (as MPPICFoam)
        fvVectorMatrix cloudSU(kinematicCloud.SU(Uc));
        volVectorField cloudVolSUSu
        (
            IOobject
            (
                "cloudVolSUSu",
                runTime.timeName(),
                mesh
            ),
            mesh,
            dimensionedVector(cloudSU.dimensions()/dimVolume, Zero),
            zeroGradientFvPatchVectorField::typeName
        );
        cloudVolSUSu.primitiveFieldRef() = -cloudSU.source()/mesh.V();
        cloudVolSUSu.correctBoundaryConditions();
        cloudSU.source() = Zero;

        // Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            #include "UcEqn.H"

            // PISO loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                gasTurbulence->correct();
            }
        }

        if (!writeOrSay(runTime))
        {
            // The flag stays: the next run moves this time aside
            FatalErrorInFunction
                << "Writing time " << runTime.timeName() << " failed (disk"
                << " full, a quota, or no write permission): that time"
                << " folder is incomplete. Free space and run again: it"
                << " restarts from the last complete time" << exit(FatalError);
        }

        runTime.printExecutionTime(Info);
    }

    writes.done();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
