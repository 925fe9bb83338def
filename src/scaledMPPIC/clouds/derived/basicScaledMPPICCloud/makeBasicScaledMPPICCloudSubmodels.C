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
    Run-time selection tables and models of basicScaledMPPICCloud: the
    scaling models, the solids-fraction models, and its MPPIC sub-models (packing with our scaled
    explicit, implicit and stressGradient models, OpenFOAM's damping and
    isotropy models).
    Forces, injection, patch interaction and the other kinematic sub-models
    are those of OpenFOAM's kinematic cloud, in its library.

\*---------------------------------------------------------------------------*/

#include "basicScaledMPPICCloud.H"

// Implicit.C uses fvc::ddt without including it
#include "fvcDdt.H"

#include "makeMPPICParcelDampingModels.H"
#include "makeMPPICParcelIsotropyModels.H"

#include "NoPacking.H"
#include "ScaledExplicit.H"
#include "ScaledImplicit.H"
#include "StressGradient.H"

#include "EMMSBubblingDragForce.H"
#include "SolidsFields.H"
#include "EscapeAccounting.H"
#include "TrackingLimit.H"

#include "NoScaling.H"
#include "Similarity.H"
#include "PowerScaling.H"

#include "CellSolidsFraction.H"
#include "DualSolidsFraction.H"
#include "EvenDualSolidsFraction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeScalingModel(basicScaledMPPICCloud);
makeScalingModelType(NoScaling, basicScaledMPPICCloud);
makeScalingModelType(Similarity, basicScaledMPPICCloud);
makeScalingModelType(PowerScaling, basicScaledMPPICCloud);

makeSolidsFractionModel(basicScaledMPPICCloud);
makeSolidsFractionModelType(CellSolidsFraction, basicScaledMPPICCloud);
makeSolidsFractionModelType(DualSolidsFraction, basicScaledMPPICCloud);
makeSolidsFractionModelType(EvenDualSolidsFraction, basicScaledMPPICCloud);

// Into OpenFOAM's force table of the kinematic cloud (a name of our own)
makeParticleForceModelType(EMMSBubblingDragForce, basicScaledMPPICCloud);
makeCloudFunctionObjectType(SolidsFields, basicScaledMPPICCloud);

// Not selected by name: the cloud adds them itself (ScalingCloud)
namespace Foam
{
    defineNamedTemplateTypeNameAndDebug
    (
        EscapeAccounting<basicScaledMPPICCloud::kinematicCloudType>,
        0
    );
    defineNamedTemplateTypeNameAndDebug
    (
        TrackingLimit<basicScaledMPPICCloud::kinematicCloudType>,
        0
    );
}

makeMPPICParcelDampingModels(basicScaledMPPICCloud);
makeMPPICParcelIsotropyModels(basicScaledMPPICCloud);

makePackingModel(basicScaledMPPICCloud);
makePackingModelType(NoPacking, basicScaledMPPICCloud);
makePackingModelType(ScaledExplicit, basicScaledMPPICCloud);
makePackingModelType(ScaledImplicit, basicScaledMPPICCloud);
makePackingModelType(StressGradient, basicScaledMPPICCloud);

// The base of ScaledImplicit, not selectable itself, needs its type name
defineNamedTemplateTypeNameAndDebug
(
    Foam::PackingModels::Implicit<MPPICCloudType>,
    0
);

// ************************************************************************* //
