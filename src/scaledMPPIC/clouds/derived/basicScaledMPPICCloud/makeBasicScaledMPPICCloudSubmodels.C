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
    Run-time selection tables and models of basicScaledMPPICCloud's MPPIC
    sub-models. Forces, injection, patch interaction and the other kinematic
    sub-models are those of OpenFOAM's kinematic cloud, in its library.

\*---------------------------------------------------------------------------*/

#include "basicScaledMPPICCloud.H"

// Implicit.C uses fvc::ddt without including it
#include "fvcDdt.H"

#include "makeMPPICParcelDampingModels.H"
#include "makeMPPICParcelIsotropyModels.H"
#include "makeMPPICParcelPackingModels.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeMPPICParcelDampingModels(basicScaledMPPICCloud);
makeMPPICParcelIsotropyModels(basicScaledMPPICCloud);
makeMPPICParcelPackingModels(basicScaledMPPICCloud);

// ************************************************************************* //
