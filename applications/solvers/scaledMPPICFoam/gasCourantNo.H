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
    The Courant number of the gas face flux phic (not of the interstitial
    velocity, as MPPICFoam). Sets CoNum for setDeltaT.H, and gasCourant for
    the same figure later in the step.

\*---------------------------------------------------------------------------*/

// The largest and the mean Courant number of phic as it is now (the solver
// asks again after the gas solve, for the divergence guard)
auto gasCourant = [&](scalar& meanCo)
{
    meanCo = 0;
    if (!mesh.nInternalFaces())
    {
        return scalar(0);
    }
    const scalarField sumPhi
    (
        fvc::surfaceSum(mag(phic))().primitiveField()
    );
    meanCo =
        0.5*(gSum(sumPhi)/gSum(mesh.V().field()))*runTime.deltaTValue();
    return 0.5*gMax(sumPhi/mesh.V().field())*runTime.deltaTValue();
};

scalar meanCoNum = 0.0;
scalar CoNum = gasCourant(meanCoNum);

Info<< "Courant Number mean: " << meanCoNum
    << " max: " << CoNum << endl;

// ************************************************************************* //
