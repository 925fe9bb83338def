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

#include "StressGradient.H"
#include "ScaledParticleStress.H"
#include "IOmanip.H"
#include "cloudAverages.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::PackingModels::StressGradient<CloudType>::StressGradient
(
    const dictionary& dict,
    CloudType& owner
)
:
    PackingModel<CloudType>(dict, owner, typeName),
    alphaLinear_(this->coeffDict().template get<scalar>("alphaLinear")),
    volumeAverage_(nullptr),
    stressAverage_(nullptr)
{
    const dictionary& stressDict =
        this->coeffDict().subDict(ParticleStressModel::typeName);
    ScaledParticleStress::checkPackingLimit(stressDict);

    const scalar alphaPacked = this->particleStressModel_->alphaPacked();
    if (!(alphaLinear_ > 0 && alphaLinear_ < alphaPacked))
    {
        FatalIOErrorInFunction(this->coeffDict())
            << setprecision(6) << "alphaLinear " << alphaLinear_
            << ": the solids fraction above which the stress is continued"
            << " linearly must lie in (0, "
            << "alphaPacked " << alphaPacked << ")" << exit(FatalIOError);
    }

    const scalarField a(1, alphaLinear_), one(1, 1.0);
    Info<< "    stressGradient: tau(alphaLinear " << alphaLinear_ << ") = "
        << this->particleStressModel_->tau(a, one, one)()[0]
        << ", slope above "
        << this->particleStressModel_->dTaudTheta(a, one, one)()[0]
        << " (stress units of the model)" << endl;
}


template<class CloudType>
Foam::PackingModels::StressGradient<CloudType>::StressGradient
(
    const StressGradient<CloudType>& cm
)
:
    PackingModel<CloudType>(cm),
    alphaLinear_(cm.alphaLinear_),
    volumeAverage_(cm.volumeAverage_),
    stressAverage_(cm.stressAverage_.valid() ? cm.stressAverage_->clone() : nullptr)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::tmp<Foam::Field<Foam::scalar>>
Foam::PackingModels::StressGradient<CloudType>::tau
(
    const Field<scalar>& alpha,
    const Field<scalar>& rho,
    const Field<scalar>& uSqr
) const
{
    const scalarField bounded(min(alpha, alphaLinear_));
    const scalarField excess(max(alpha - alphaLinear_, scalar(0)));

    // The slope at alphaLinear (taken there: the model's slope may divide
    // by alpha, which is zero in empty cells)
    const scalarField atLinear(alpha.size(), alphaLinear_);

    return
        this->particleStressModel_->tau(bounded, rho, uSqr)
      + excess*this->particleStressModel_->dTaudTheta(atLinear, rho, uSqr);
}


template<class CloudType>
void Foam::PackingModels::StressGradient<CloudType>::cacheFields
(
    const bool store
)
{
    PackingModel<CloudType>::cacheFields(store);

    if (!store)
    {
        volumeAverage_ = nullptr;
        stressAverage_.clear();
        return;
    }

    volumeAverage_ = &cloudAverage<scalar>(this->owner(), "volumeAverage");
    const auto& rhoAverage = cloudAverage<scalar>(this->owner(), "rhoAverage");
    const auto& uSqrAverage =
        cloudAverage<scalar>(this->owner(), "uSqrAverage");

    stressAverage_ = newCloudAverage<scalar>(this->owner(), "stressAverage");

    // The averaging's values (cells, and points for dual averaging), each
    // list through the bounded stress
    AveragingMethod<scalar>& stress = stressAverage_();
    forAll(stress, i)
    {
        stress[i] = tau((*volumeAverage_)[i], rhoAverage[i], uSqrAverage[i]);
    }
}


template<class CloudType>
Foam::vector
Foam::PackingModels::StressGradient<CloudType>::velocityCorrection
(
    typename CloudType::parcelType& p,
    const scalar deltaT
) const
{
    const tetIndices tetIs(p.currentTetIndices());

    // Bounded below: a parcel alone in dilute gas feels a vanishing stress
    const scalar alpha =
        max(volumeAverage_->interpolate(p.coordinates(), tetIs), 1e-3);
    const vector tauGrad =
        stressAverage_->interpolateGrad(p.coordinates(), tetIs);

    // 1/k^m of this parcel: the scaled inter-particle force (Eq. 43)
    return
        this->owner().scalingModel().factor(p.nParticle())
       *(-deltaT*tauGrad/(p.rho()*alpha));
}


// ************************************************************************* //
