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
    Foam::ScalingCloud

Description
    The cloud layer of scaledMPPICFoam, between OpenFOAM's KinematicCloud
    and MPPICCloud:

        MPPICCloud<ScalingCloud<KinematicCloud<Cloud<parcel>>>>

    Being a type of its own, it gives the MPPIC sub-models (packing, damping,
    isotropy) run-time selection tables of their own, so that our packing
    models can take the standard names (explicit, implicit) without touching
    the stock solver's tables. Being below MPPICCloud, it is constructed
    before the MPPIC sub-models, which may therefore use what it owns:
    the scaling model (subModels/scalingModel) that gives the packing
    models the factor 1/k^m of a parcel (see ScalingModel).
    It adds the cloud function object EscapeAccounting, which sums the mass
    leaving through escape patches (escapedMass()) for the divergence guard.
    It also rejects parcel properties that would make the run meaningless
    (rho0, alphaMax, nParticle of the injection models), gives the gas its
    solids volume fraction by the selected SolidsFractionModel, and prints
    the parcel scaling (ScalingModel::report) after the first step with
    parcels.

Usage
    \verbatim
    subModels
    {
        scalingModel    similarity;     // see ScalingModel
    }
    solution
    {
        solidsFraction  dual;           // see SolidsFractionModel
    }
    \endverbatim

SourceFiles
    ScalingCloud.C

\*---------------------------------------------------------------------------*/

#ifndef ScalingCloud_H
#define ScalingCloud_H

#include "fvMesh.H"
#include "volFields.H"
#include "ScalingModel.H"
#include "SolidsFractionModel.H"
#include "particleTetCache.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class ScalingCloud Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ScalingCloud
:
    public CloudType
{
    // Private data

        //- The scaling of the inter-particle force with n_p
        autoPtr<ScalingModel<ScalingCloud<CloudType>>> scalingModel_;

        //- How the parcels give the gas its solids fraction
        autoPtr<SolidsFractionModel<ScalingCloud<CloudType>>>
            solidsFractionModel_;

        //- The solids fraction the gas saw last (<cloud>:solidsFraction,
        //  registered for function objects, not written)
        autoPtr<volScalarField> solidsFraction_;

        //- Whether the parcel scaling has been reported
        bool scalingReported_;

        //- The tet transforms the parcels track with (solution
        //  trackingGeometry cached), or nullptr (recomputed, OpenFOAM's)
        autoPtr<particleTetCache> tetCache_;


    // Private Member Functions

        //- Read solution/trackingGeometry and build the tet cache for it
        void selectTrackingGeometry();

        //- Reject inputs that OpenFOAM would run on with (or crash with a
        //  floating-point trap on): rho0 <= 0, alphaMax outside (0, 1],
        //  an injection's nParticle <= 0
        void checkProperties() const;



public:

    // Public typedefs

        //- Type of cloud this cloud was instantiated for
        typedef CloudType cloudType;

        //- Type of parcel the cloud was instantiated for
        typedef typename CloudType::parcelType parcelType;

        //- Convenience typedef for this cloud type
        typedef ScalingCloud<CloudType> scalingCloudType;


    // Constructors

        //- Construct given carrier fields
        ScalingCloud
        (
            const word& cloudName,
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& mu,
            const dimensionedVector& g,
            bool readFields = true
        );

        //- Copy constructor with new name
        ScalingCloud(ScalingCloud<CloudType>& c, const word& name);

        //- Copy constructor with new name, creating a bare cloud
        ScalingCloud
        (
            const fvMesh& mesh,
            const word& name,
            const ScalingCloud<CloudType>& c
        );

        //- No copy construct
        ScalingCloud(const ScalingCloud&) = delete;

        //- No copy assignment
        void operator=(const ScalingCloud&) = delete;


    //- Destructor
    virtual ~ScalingCloud() = default;


    // Member Functions

        //- The scaling model
        const ScalingModel<ScalingCloud<CloudType>>& scalingModel() const
        {
            return *scalingModel_;
        }

        //- Solid mass that left through the patches the patch interaction
        //  declares an escape, on this processor (EscapeAccounting)
        scalar escapedMass() const;

        //- The parcels whose tracking ran away (TrackingLimit removed
        //  them) on this processor, and what the first of them was
        label runawayParcels(string& first) const;

        //- Update and return the solids volume fraction the gas sees
        //  (solution/solidsFraction), kept as <cloud>:solidsFraction
        const volScalarField& solidsFraction();

        //- After a step: OpenFOAM's, then the scaling report once the
        //  cloud holds parcels (the initial bed arrives in the first step)
        void postEvolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ScalingCloud.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
