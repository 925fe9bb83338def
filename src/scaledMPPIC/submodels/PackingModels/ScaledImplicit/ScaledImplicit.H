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
    Foam::PackingModels::ScaledImplicit

Description
    The implicit MPPIC packing model with the scaled inter-particle stress.
    OpenFOAM's implicit algorithm solves, on the grid, for the volume
    fraction that the solid stress tau (paper Eq. 26) relaxes towards, and
    corrects the parcels with the resulting flux. Here the stress and its
    derivative are multiplied, cell by cell, by the parcel-volume-weighted
    mean factor 1/k^m of the parcels in the cell (paper Eq. 35, 43), taken
    from the cloud's scaling model. That is exact where the parcels of a
    cell carry one n_p (a uniform n_p everywhere, as in the tutorials); a
    cell that mixes n_p gets its mean factor. With m = 0 the results are
    those of OpenFOAM's implicit model.

Usage
    \verbatim
    subModels
    {
        scalingModel    similarity;
        packingModel    implicit;
        implicitCoeffs
        {
            alphaMin        0.0001;
            rhoMin          1.0;
            applyLimiting   true;
            applyGravity    false;
            particleStressModel
            {
                type        HarrisCrighton;
                alphaPacked 0.6;
                pSolid      10.0;
                beta        2.0;
                eps         1.0e-7;
            }
        }
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef ScaledImplicit_H
#define ScaledImplicit_H

#include "Implicit.H"
#include "ScaledParticleStress.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace PackingModels
{

template<class CloudType>
class ScaledImplicit
:
    public Implicit<CloudType>
{
    //- The wrapped particle stress model of the base
    ScaledParticleStress& scaledStress()
    {
        return refCast<ScaledParticleStress>(this->particleStressModel_());
    }

public:

    //- Runtime type information
    TypeName("implicit");


    // Constructors

        //- Construct from the subModels dictionary and the cloud
        ScaledImplicit(const dictionary& dict, CloudType& owner)
        :
            Implicit<CloudType>(dict, owner)
        {
            // Wrap the stress model, so that the algorithm sees the scaled
            // stress
            this->particleStressModel_.reset
            (
                new ScaledParticleStress
                (
                    this->coeffDict().subDict(ParticleStressModel::typeName),
                    std::move(this->particleStressModel_)
                )
            );
        }

        //- Construct copy
        ScaledImplicit(const ScaledImplicit<CloudType>& cm) = default;

        //- Construct and return a clone
        virtual autoPtr<PackingModel<CloudType>> clone() const
        {
            return autoPtr<PackingModel<CloudType>>
            (
                new ScaledImplicit<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~ScaledImplicit() = default;


    // Member Functions

        //- Compute (store true) or free (false) the correction fields,
        //  with the stress of each cell times its mean 1/k^m
        virtual void cacheFields(const bool store)
        {
            if (store)
            {
                scaledStress().setFactor
                (
                    this->owner().scalingModel().cellFactor()
                );
            }
            Implicit<CloudType>::cacheFields(store);
        }
};


} // End namespace PackingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
