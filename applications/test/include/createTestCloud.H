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
    For the test applications: the gas fields of a case at the current time
    and the cloud "kinematicCloud" on them, as scaledMPPICFoam makes them.
    Needs mesh and runTime.

\*---------------------------------------------------------------------------*/

#include "readGravitationalAcceleration.H"

const word phase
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

volVectorField Uc
(
    IOobject
    (
        IOobject::groupName("U", phase),
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ
    ),
    mesh
);
surfaceScalarField phic
(
    IOobject
    (
        IOobject::groupName("phi", phase),
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT
    ),
    linearInterpolate(Uc) & mesh.Sf()
);
singlePhaseTransportModel transport(Uc, phic);
volScalarField rhoc
(
    IOobject(IOobject::groupName("rho", phase), runTime.timeName(), mesh),
    mesh,
    dimensionedScalar
    (
        IOobject::groupName("rho", phase),
        dimDensity,
        transport
    )
);
volScalarField muc
(
    IOobject(IOobject::groupName("mu", phase), runTime.timeName(), mesh),
    rhoc*transport.nu()
);
volScalarField alphac
(
    IOobject
    (
        IOobject::groupName("alpha", phase),
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ
    ),
    mesh
);

basicScaledMPPICCloud cloud("kinematicCloud", rhoc, Uc, muc, g);

// ************************************************************************* //
