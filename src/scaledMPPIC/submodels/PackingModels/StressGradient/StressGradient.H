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

Class
    Foam::PackingModels::StressGradient

Description
    The inter-particle force of the MP-PIC parcel equation (paper Eq. 25,
    43) applied to every parcel, as in the original MP-PIC of Snider:

        dU = -(1/k^m) dt grad(tau)/(rho_p alpha)          (paper Eq. 35, 43)

    with the particle stress tau of a particle stress model (for example
    HarrisCrighton, paper Eq. 26) on the cloud's averaging, and 1/k^m of the
    parcel from the cloud's scaling model.

    Why not OpenFOAM's explicit model: that model corrects only parcels that
    move up the volume-fraction gradient and limits the correction by their
    own velocity, so its corrections do not sum to the stress force; in a
    bubbling bed their sum is a net downward force of 0.2-0.4 g that takes
    the drag beyond the bed weight and holds the bed still. Here every parcel
    gets its share of -grad(tau): over the bed the corrections sum to the
    stress on the walls, and momentum is exchanged only between parcels.

    Why the stress is continued linearly above alphaLinear: Eq. 26 diverges
    at alphaPacked, and an explicit force with the slope dtau/dalpha gives
    waves of speed c = sqrt(dtau/dalpha/(k^m rho_p)) in the packing; a time
    step is stable while c deltaT is below the cell size. Above alphaLinear
    (below alphaPacked) tau is continued with its slope there, so that c is
    bounded and a cell that parcel noise fills beyond alphaPacked is pushed
    apart by a finite force. Below alphaLinear tau is the model's.

Usage
    \verbatim
    subModels
    {
        scalingModel    similarity;
        packingModel    stressGradient;
        stressGradientCoeffs
        {
            particleStressModel
            {
                type        HarrisCrighton;
                alphaPacked 0.6;
                pSolid      10.0;
                beta        2.0;
                eps         1.0e-7;
            }
            alphaLinear     0.58;   // tau continued linearly above
        }
    }
    \endverbatim

SourceFiles
    StressGradient.C

\*---------------------------------------------------------------------------*/

#ifndef StressGradient_H
#define StressGradient_H

#include "PackingModel.H"
#include "AveragingMethod.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace PackingModels
{

template<class CloudType>
class StressGradient
:
    public PackingModel<CloudType>
{
    // Private data

        //- Solids fraction above which tau is continued linearly
        scalar alphaLinear_;

        //- Volume fraction average (the cloud's)
        const AveragingMethod<scalar>* volumeAverage_;

        //- Stress average field
        autoPtr<AveragingMethod<scalar>> stressAverage_;


public:

    //- Runtime type information
    TypeName("stressGradient");


    // Constructors

        //- Construct from the subModels dictionary and the cloud
        StressGradient(const dictionary& dict, CloudType& owner);

        //- Construct copy
        StressGradient(const StressGradient<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<PackingModel<CloudType>> clone() const
        {
            return autoPtr<PackingModel<CloudType>>
            (
                new StressGradient<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~StressGradient() = default;


    // Member Functions

        //- The stress: the model's up to alphaLinear, linear above
        tmp<Field<scalar>> tau
        (
            const Field<scalar>& alpha,
            const Field<scalar>& rho,
            const Field<scalar>& uSqr
        ) const;

        //- Compute (store true) or free (false) the stress field
        virtual void cacheFields(const bool store);

        //- The velocity correction of a parcel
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
    #include "StressGradient.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
