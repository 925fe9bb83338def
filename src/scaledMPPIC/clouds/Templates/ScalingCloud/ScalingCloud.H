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
    (rho0, alphaMax, nParticle of the injection models), and gives the gas
    its solids volume fraction (solidsFraction()) as the case selects.

Usage
    \verbatim
    solution
    {
        // cell: each parcel's volume in the cell that holds it (OpenFOAM's
        //       theta(), the default); dual: deposited through the dual
        //       mesh, continuous and conservative (dualDeposition)
        solidsFraction  dual;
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

        //- Deposit the solids fraction through the dual mesh (else: cell)
        bool dualSolidsFraction_;


    // Private Member Functions

        //- Reject inputs that OpenFOAM would run on with (or crash with a
        //  floating-point trap on): rho0 <= 0, alphaMax outside (0, 1],
        //  an injection's nParticle <= 0
        void checkProperties() const;

        //- Read solution/solidsFraction (cell or dual)
        bool readSolidsFraction() const;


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

        //- The solids volume fraction the gas sees (solution/solidsFraction)
        tmp<volScalarField> solidsFraction() const;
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
