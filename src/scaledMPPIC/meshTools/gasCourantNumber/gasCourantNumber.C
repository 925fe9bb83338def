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

#include "gasCourantNumber.H"
#include "fvMesh.H"
#include "fvcSurfaceIntegrate.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::scalar Foam::gasCourantNumber
(
    const surfaceScalarField& phi,
    scalar& meanCo
)
{
    const fvMesh& mesh = phi.mesh();
    meanCo = 0;
    if (!mesh.nInternalFaces())
    {
        return 0;
    }
    const scalar deltaT = mesh.time().deltaTValue();
    const scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi))().primitiveField()
    );
    meanCo = 0.5*(gSum(sumPhi)/gSum(mesh.V().field()))*deltaT;
    return 0.5*gMax(sumPhi/mesh.V().field())*deltaT;
}


Foam::scalar Foam::gasCourantNumber(const surfaceScalarField& phi)
{
    scalar meanCo = 0;
    return gasCourantNumber(phi, meanCo);
}


Foam::word Foam::continuousPhase(const objectRegistry& obr)
{
    const IOdictionary* transport =
        obr.findObject<IOdictionary>("transportProperties");
    if (transport && transport->found("continuousPhase"))
    {
        return transport->get<word>("continuousPhase");
    }
    return word::null;
}


// ************************************************************************* //
