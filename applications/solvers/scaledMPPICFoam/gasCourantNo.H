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
    velocity, as MPPICFoam): CoNum for setDeltaT.H, the figure the
    function objects report (gasCourantNumber).

\*---------------------------------------------------------------------------*/

scalar meanCoNum = 0.0;
const scalar CoNum = gasCourantNumber(phic, meanCoNum);

Info<< "Courant Number mean: " << meanCoNum
    << " max: " << CoNum << endl;

// ************************************************************************* //
