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

\*---------------------------------------------------------------------------*/

#include "bedMonitor.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "uniformDimensionedFields.H"
#include "kinematicCloud.H"
#include "gasCourantNumber.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(bedMonitor, 0);
    addToRunTimeSelectionTable(functionObject, bedMonitor, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::bedMonitor::bedMonitor
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    cloudName_("kinematicCloud"),
    alphaName_("alpha"),
    phiName_("phi"),
    bedThreshold_(0.1),
    geometrySet_(false),
    up_(Zero),
    bottom_(0),
    gravity_(0),
    clock_(),
    startTime_(runTime.value()),
    endTime_(runTime.endTime().value()),
    parcels_(0),
    bedHeight_(0),
    Co_(0),
    wall_(0),
    left_(0),
    dragSupport_(0)
{
    read(dict);

    if (writeToFile())
    {
        OFstream& os = file();
        writeHeader(os, "bedMonitor: the progress of the run");
        writeCommented(os, "Time");
        writeTabbed(os, "parcels");
        writeTabbed(os, "bedHeight");
        writeTabbed(os, "Courant");
        writeTabbed(os, "deltaT");
        writeTabbed(os, "wallTime");
        writeTabbed(os, "timeLeft");
        writeTabbed(os, "dragSupport");
        os  << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::bedMonitor::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    const word phase(continuousPhase(mesh_));
    cloudName_ = dict.getOrDefault<word>("cloud", "kinematicCloud");
    alphaName_ =
        dict.getOrDefault<word>("alpha", IOobject::groupName("alpha", phase));
    phiName_ =
        dict.getOrDefault<word>("phi", IOobject::groupName("phi", phase));
    bedThreshold_ = dict.getOrDefault<scalar>("bedThreshold", 0.1);
    if (!(bedThreshold_ > 0 && bedThreshold_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "bedThreshold " << bedThreshold_ << ": a solids volume"
            << " fraction in (0, 1)" << exit(FatalIOError);
    }
    return true;
}


bool Foam::functionObjects::bedMonitor::execute()
{
    const volScalarField& alpha = lookupObject<volScalarField>(alphaName_);
    const surfaceScalarField& phi = lookupObject<surfaceScalarField>(phiName_);
    const kinematicCloud& cloud = lookupObject<kinematicCloud>(cloudName_);

    // Up and the mesh's lowest point along it: once (again only if the
    // mesh moves), not a pass over the points and a reduction every step
    if (!geometrySet_ || mesh_.moving())
    {
        // against gravity, if the run has one (OpenFOAM's solvers keep g
        // in the Time's registry, meshObjects::gravity)
        const auto* g = findObject<uniformDimensionedVectorField>("g");
        if (!g)
        {
            g = time_.findObject<uniformDimensionedVectorField>("g");
        }
        gravity_ = g ? mag(g->value()) : 0;
        up_ =
            (g && mag(g->value()) > 0)
          ? vector(-g->value()/mag(g->value()))
          : vector(0, 0, 1);
        bottom_ = gMin(mesh_.points() & up_);
        geometrySet_ = true;
    }
    const vector& up = up_;

    scalar top = -GREAT;
    forAll(alpha, celli)
    {
        if (1 - alpha[celli] > bedThreshold_)
        {
            top = max(top, mesh_.C()[celli] & up);
        }
    }
    reduce(top, maxOp<scalar>());

    parcels_ = returnReduce(cloud.nParcels(), sumOp<label>());
    bedHeight_ = (top > -GREAT) ? top - bottom_ : 0;
    Co_ = gasCourantNumber(phi);

    // The gas's force on the parcels over the step, -UTrans/deltaT (UTrans:
    // the momentum the cloud gave the gas), along up, over their weight
    const auto* UTrans =
        findObject<volVectorField::Internal>(cloudName_ + ":UTrans");
    const scalar weight =
        returnReduce(cloud.massInSystem(), sumOp<scalar>())*gravity_;
    dragSupport_ =
        (UTrans && weight > 0)
      ? -(gSum(UTrans->field()) & up)/(time_.deltaTValue()*weight)
      : 0;

    // stopAt writeNow moves Time's end time out of reach: then against the
    // one it had
    const bool toEndTime = (time_.stopAt() == Time::saEndTime);
    if (toEndTime)
    {
        endTime_ = time_.endTime().value();
    }
    wall_ = clock_.elapsedTime();
    const scalar done = time_.value() - startTime_;
    const scalar todo = max(endTime_ - time_.value(), 0);
    left_ = (done > 0) ? wall_*todo/done : 0;

    Info<< "Progress: t = " << time_.timeName()
        << " / " << endTime_
        << " s (" << label(100*done/max(done + todo, SMALL) + 0.5) << "%)"
        << ", parcels " << parcels_
        << ", bed " << bedHeight_ << " m"
        << ", dt " << time_.deltaTValue()
        << ", Co max " << Co_
        << ", wall " << label(wall_) << " s";
    if (toEndTime)
    {
        Info<< ", left " << label(left_) << " s" << nl << endl;
    }
    else
    {
        Info<< ", stopping: this time is written" << nl << endl;
    }

    return true;
}


bool Foam::functionObjects::bedMonitor::write()
{
    if (writeToFile())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        os  << token::TAB << parcels_
            << token::TAB << bedHeight_
            << token::TAB << Co_
            << token::TAB << time_.deltaTValue()
            << token::TAB << wall_
            << token::TAB << left_
            << token::TAB << dragSupport_
            << endl;
    }
    return true;
}


// ************************************************************************* //
