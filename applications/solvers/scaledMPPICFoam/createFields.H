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
    Gas, transport, turbulence and cloud of scaledMPPICFoam.

\*---------------------------------------------------------------------------*/

#include "readGravitationalAcceleration.H"

const word gasPhaseName
(
    IOdictionary
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ
        )
    ).get<word>("continuousPhase")
);

Info<< "Reading field U\n" << endl;
volVectorField Uc
(
    IOobject
    (
        IOobject::groupName("U", gasPhaseName),
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading/calculating the gas face flux field phi\n" << endl;
surfaceScalarField phic
(
    IOobject
    (
        IOobject::groupName("phi", gasPhaseName),
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    linearInterpolate(Uc) & mesh.Sf()
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

Info<< "Creating the gas transport model\n" << endl;
singlePhaseTransportModel gasTransport(Uc, phic);

const dimensionedScalar rhocValue
(
    IOobject::groupName("rho", gasPhaseName),
    dimDensity,
    gasTransport
);

volScalarField rhoc
(
    IOobject
    (
        rhocValue.name(),
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    mesh,
    rhocValue
);

volScalarField muc
(
    IOobject
    (
        IOobject::groupName("mu", gasPhaseName),
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    rhoc*gasTransport.nu()
);

// The gas volume fraction must exist before the cloud: its drag models
// look it up by name.
Info<< "Creating field alpha\n" << endl;
volScalarField alphac
(
    IOobject
    (
        IOobject::groupName("alpha", gasPhaseName),
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar(dimless, Zero)
);

// A gas fraction read from the start time must be one (the solver
// recomputes it from the parcels, but a value outside (0, 1] says that the
// case is not what its author meant)
if (alphac.headerOk())
{
    const scalar lo = gMin(alphac.primitiveField());
    const scalar hi = gMax(alphac.primitiveField());
    if (!(lo > 0 && hi <= 1))
    {
        FatalIOErrorInFunction(alphac.objectPath())
            << "The gas volume fraction " << alphac.name() << " of time "
            << runTime.timeName() << " lies in [" << lo << ", " << hi
            << "]: a volume fraction in (0, 1]" << exit(FatalIOError);
    }
}

const word kinematicCloudName
(
    args.get<word>("cloud", "kinematicCloud")
);

Info<< "Constructing kinematicCloud " << kinematicCloudName << endl;
basicScaledMPPICCloud kinematicCloud
(
    kinematicCloudName,
    rhoc,
    Uc,
    muc,
    g
);

// The least gas volume fraction: one less the packing limit of the parcels
const scalar alphacMin
(
    1.0
  - kinematicCloud.particleProperties().subDict("constantProperties")
   .get<scalar>("alphaMax")
);

alphac = max(1.0 - kinematicCloud.solidsFraction(), alphacMin);
alphac.correctBoundaryConditions();

surfaceScalarField alphacf("alphacf", fvc::interpolate(alphac));

surfaceScalarField alphaPhic
(
    IOobject::groupName("alphaPhi", gasPhaseName),
    alphacf*phic
);

autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>>
gasTurbulence
(
    PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
    (
        alphac,
        Uc,
        alphaPhic,
        phic,
        gasTransport
    )
);

// ************************************************************************* //
