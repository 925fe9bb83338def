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

Typedef
    Foam::basicScaledMPPICCloud

Description
    The cloud of scaledMPPICFoam: OpenFOAM's kinematic MPPIC parcel in an
    MPPIC cloud with the ScalingCloud layer, so that its MPPIC sub-models
    have run-time selection tables of their own.

\*---------------------------------------------------------------------------*/

#ifndef basicScaledMPPICCloud_H
#define basicScaledMPPICCloud_H

#include "Cloud.H"
#include "KinematicCloud.H"
#include "ScalingCloud.H"
#include "MPPICCloud.H"
#include "basicKinematicMPPICParcel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    typedef MPPICCloud
    <
        ScalingCloud
        <
            KinematicCloud
            <
                Cloud
                <
                    basicKinematicMPPICParcel
                >
            >
        >
    > basicScaledMPPICCloud;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
