/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | scaledMPPICFoam: scaled MP-PIC for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2013-2016 OpenFOAM Foundation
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

Class
    Foam::PackingModels::ScaledExplicit

Description
    The explicit MPPIC packing model with the scaled inter-particle force.
    Each parcel gets the velocity correction of the solid stress tau
    (paper Eq. 26, the particle stress model) where it moves towards denser
    packing,

        dU = -(1/k^m) dt grad(tau)/(rho_p alpha)          (paper Eq. 35, 43)

    with the factor 1/k^m of that parcel from the cloud's scaling model,
    applied before the correction-limiting method (OpenFOAM's explicit
    model, of which this is the scaled form; m = 0 gives its results).

Usage
    \verbatim
    subModels
    {
        scalingModel    similarity;
        packingModel    explicit;
        explicitCoeffs
        {
            particleStressModel
            {
                type        HarrisCrighton;
                alphaPacked 0.6;
                pSolid      10.0;
                beta        2.0;
                eps         1.0e-7;
            }
            correctionLimitingMethod
            {
                type        absolute;
                e           0.9;
            }
        }
    }
    \endverbatim

SourceFiles
    ScaledExplicit.C

\*---------------------------------------------------------------------------*/

#ifndef ScaledExplicit_H
#define ScaledExplicit_H

#include "PackingModel.H"
#include "AveragingMethod.H"
#include "CorrectionLimitingMethod.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace PackingModels
{

template<class CloudType>
class ScaledExplicit
:
    public PackingModel<CloudType>
{
    // Private data

        //- Volume fraction average (the cloud's)
        const AveragingMethod<scalar>* volumeAverage_;

        //- Velocity average (the cloud's)
        const AveragingMethod<vector>* uAverage_;

        //- Stress average field
        autoPtr<AveragingMethod<scalar>> stressAverage_;

        //- Correction limiter
        autoPtr<CorrectionLimitingMethod> correctionLimiting_;


public:

    //- Runtime type information
    TypeName("explicit");


    // Constructors

        //- Construct from the subModels dictionary and the cloud
        ScaledExplicit(const dictionary& dict, CloudType& owner);

        //- Construct copy
        ScaledExplicit(const ScaledExplicit<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<PackingModel<CloudType>> clone() const
        {
            return autoPtr<PackingModel<CloudType>>
            (
                new ScaledExplicit<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~ScaledExplicit() = default;


    // Member Functions

        //- Compute (store true) or free (false) the stress field
        virtual void cacheFields(const bool store);

        //- The scaled correction of a parcel before limiting (zero where
        //  the parcel moves towards looser packing)
        vector stressCorrection
        (
            typename CloudType::parcelType& p,
            const scalar deltaT
        ) const;

        //- The same, given the parcel's tetrahedron and the mean velocity
        //  there (which velocityCorrection needs too)
        vector stressCorrection
        (
            typename CloudType::parcelType& p,
            const scalar deltaT,
            const tetIndices& tetIs,
            const vector& uMean
        ) const;

        //- The limited velocity correction of a parcel
        virtual vector velocityCorrection
        (
            typename CloudType::parcelType& p,
            const scalar deltaT
        ) const;
};


} // End namespace PackingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ScaledExplicit.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
