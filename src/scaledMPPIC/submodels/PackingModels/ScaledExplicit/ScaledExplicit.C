/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | scaledMPPICFoam: scaled MP-PIC for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2013-2017 OpenFOAM Foundation
-------------------------------------------------------------------------------
License
    This file is part of scaledMPPICFoam, built on OpenFOAM.

    scaledMPPICFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version. See the file LICENSE.

    It follows OpenFOAM's Explicit packing model
    (src/lagrangian/intermediate/submodels/MPPIC/PackingModels/Explicit),
    whose notice is kept above.

\*---------------------------------------------------------------------------*/

#include "ScaledExplicit.H"
#include "ScaledParticleStress.H"
#include "cloudAverages.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::PackingModels::ScaledExplicit<CloudType>::ScaledExplicit
(
    const dictionary& dict,
    CloudType& owner
)
:
    PackingModel<CloudType>(dict, owner, typeName),
    volumeAverage_(nullptr),
    uAverage_(nullptr),
    stressAverage_(nullptr),
    correctionLimiting_
    (
        CorrectionLimitingMethod::New
        (
            this->coeffDict().subDict(CorrectionLimitingMethod::typeName)
        )
    )
{
    ScaledParticleStress::checkPackingLimit
    (
        this->coeffDict().subDict(ParticleStressModel::typeName)
    );
}


template<class CloudType>
Foam::PackingModels::ScaledExplicit<CloudType>::ScaledExplicit
(
    const ScaledExplicit<CloudType>& cm
)
:
    PackingModel<CloudType>(cm),
    volumeAverage_(cm.volumeAverage_),
    uAverage_(cm.uAverage_),
    stressAverage_(cm.stressAverage_.valid() ? cm.stressAverage_->clone() : nullptr),
    correctionLimiting_(cm.correctionLimiting_->clone())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::PackingModels::ScaledExplicit<CloudType>::cacheFields
(
    const bool store
)
{
    PackingModel<CloudType>::cacheFields(store);

    if (!store)
    {
        volumeAverage_ = nullptr;
        uAverage_ = nullptr;
        stressAverage_.clear();
        return;
    }

    // The cloud's averages, made by the parcels' tracking data
    volumeAverage_ = &cloudAverage<scalar>(this->owner(), "volumeAverage");
    uAverage_ = &cloudAverage<vector>(this->owner(), "uAverage");
    const auto& rhoAverage = cloudAverage<scalar>(this->owner(), "rhoAverage");
    const auto& uSqrAverage =
        cloudAverage<scalar>(this->owner(), "uSqrAverage");

    stressAverage_ = newCloudAverage<scalar>(this->owner(), "stressAverage");

    stressAverage_() =
        this->particleStressModel_->tau
        (
            *volumeAverage_,
            rhoAverage,
            uSqrAverage
        )();
}


template<class CloudType>
Foam::vector
Foam::PackingModels::ScaledExplicit<CloudType>::stressCorrection
(
    typename CloudType::parcelType& p,
    const scalar deltaT,
    const tetIndices& tetIs,
    const vector& uMean
) const
{
    const scalar alpha =
        volumeAverage_->interpolate(p.coordinates(), tetIs);
    const vector alphaGrad =
        volumeAverage_->interpolateGrad(p.coordinates(), tetIs);
    const vector tauGrad =
        stressAverage_->interpolateGrad(p.coordinates(), tetIs);

    // Only a parcel moving up the volume fraction gradient is corrected
    if (((p.U() - uMean) & alphaGrad) > 0)
    {
        // 1/k^m of this parcel: the scaled inter-particle force (Eq. 43)
        return
            this->owner().scalingModel().factor(p.nParticle())
           *(-deltaT*tauGrad/(p.rho()*alpha));
    }

    return Zero;
}


template<class CloudType>
Foam::vector
Foam::PackingModels::ScaledExplicit<CloudType>::stressCorrection
(
    typename CloudType::parcelType& p,
    const scalar deltaT
) const
{
    const tetIndices tetIs(p.currentTetIndices());

    return stressCorrection
    (
        p,
        deltaT,
        tetIs,
        uAverage_->interpolate(p.coordinates(), tetIs)
    );
}


template<class CloudType>
Foam::vector
Foam::PackingModels::ScaledExplicit<CloudType>::velocityCorrection
(
    typename CloudType::parcelType& p,
    const scalar deltaT
) const
{
    const tetIndices tetIs(p.currentTetIndices());
    const vector uMean = uAverage_->interpolate(p.coordinates(), tetIs);

    return correctionLimiting_->limitedVelocity
    (
        p.U(),
        stressCorrection(p, deltaT, tetIs, uMean),
        uMean
    );
}


// ************************************************************************* //
