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

#include "ScalingCloud.H"
#include "EscapeAccounting.H"
#include "TrackingLimit.H"
#include "CellSolidsFraction.H"
#include "DualSolidsFraction.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::ScalingCloud<CloudType>::checkProperties() const
{
    const dictionary& props =
        this->particleProperties().subDict("constantProperties");
    const scalar rho0 = props.get<scalar>("rho0");
    if (!(rho0 > 0))
    {
        FatalIOErrorInFunction(props)
            << "rho0 " << rho0 << ": the particle density must be positive"
            << " (" << props.name() << ")"
            << exit(FatalIOError);
    }
    const scalar alphaMax = props.getOrDefault<scalar>("alphaMax", 0.9);
    if (!(alphaMax > 0 && alphaMax <= 1))
    {
        FatalIOErrorInFunction(props)
            << "alphaMax " << alphaMax << ": the largest solids fraction the"
            << " gas sees must lie in (0, 1]" << exit(FatalIOError);
    }

    // Injections with a fixed number of particles per parcel
    const dictionary* injections =
        this->subModelProperties().findDict("injectionModels");
    if (injections)
    {
        for (const entry& e : *injections)
        {
            if (!e.isDict() || !e.dict().found("nParticle"))
            {
                continue;
            }
            const scalar np = e.dict().get<scalar>("nParticle");
            if (!(np > 0))
            {
                FatalIOErrorInFunction(e.dict())
                    << "nParticle " << np << " of injection model "
                    << e.keyword() << ": a parcel must carry a positive"
                    << " number of particles"
                    << exit(FatalIOError);
            }
        }
    }
}


template<class CloudType>
void Foam::ScalingCloud<CloudType>::selectTrackingGeometry()
{
    const dictionary& dict = this->solution().dict();
    const word geometry =
        dict.getOrDefault<word>("trackingGeometry", "cached");

    if (geometry == "recomputed")
    {
        Info<< "    Tracking geometry: recomputed from the mesh at every call"
            << " (OpenFOAM's)" << endl;
    }
    else if (geometry == "cached")
    {
        tetCache_.reset(new particleTetCache(this->mesh()));
        tetCache_->activate();
        Info<< "    Tracking geometry: cached, "
            << returnReduce(tetCache_->size(), sumOp<label>()) << " tets, "
            << returnReduce(tetCache_->bytes(), sumOp<label>())/1048576.0
            << " MiB" << endl;
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "trackingGeometry " << geometry << " (solution dictionary of "
            << this->particleProperties().name() << "): unknown; allowed:"
            << " cached (the tet transforms computed once, the default) or"
            << " recomputed (from the mesh at every call)"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ScalingCloud<CloudType>::ScalingCloud
(
    const word& cloudName,
    const volScalarField& rho,
    const volVectorField& U,
    const volScalarField& mu,
    const dimensionedVector& g,
    bool readFields
)
:
    CloudType(cloudName, rho, U, mu, g, readFields),
    scalingModel_
    (
        ScalingModel<ScalingCloud<CloudType>>::New
        (
            this->subModelProperties(),
            *this
        )
    ),
    solidsFractionModel_
    (
        SolidsFractionModel<ScalingCloud<CloudType>>::New(*this)
    ),
    solidsFraction_(nullptr),
    scalingReported_(false)
{
    checkProperties();

    selectTrackingGeometry();

    // The mass through the case's escape patches, for the divergence guard
    this->functions().append(new EscapeAccounting<CloudType>(*this));

    // A stop instead of a hang when a parcel's tracking runs away
    this->functions().append(new TrackingLimit<CloudType>(*this));
}


template<class CloudType>
Foam::ScalingCloud<CloudType>::ScalingCloud
(
    ScalingCloud<CloudType>& c,
    const word& name
)
:
    CloudType(c, name),
    scalingModel_(c.scalingModel_->clone()),
    solidsFractionModel_
    (
        SolidsFractionModel<ScalingCloud<CloudType>>::New(*this)
    ),
    solidsFraction_(nullptr),
    scalingReported_(true)
{}


template<class CloudType>
Foam::ScalingCloud<CloudType>::ScalingCloud
(
    const fvMesh& mesh,
    const word& name,
    const ScalingCloud<CloudType>& c
)
:
    CloudType(mesh, name, c),
    scalingModel_(nullptr),
    solidsFractionModel_(nullptr),
    solidsFraction_(nullptr),
    scalingReported_(true)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::ScalingCloud<CloudType>::runawayParcels(string& first) const
{
    label n = 0;
    for (const auto& fo : const_cast<ScalingCloud&>(*this).functions())
    {
        if (isA<TrackingLimit<CloudType>>(fo))
        {
            const auto& tl = refCast<const TrackingLimit<CloudType>>(fo);
            n += tl.removed();
            if (first.empty())
            {
                first = tl.first();
            }
        }
    }
    return n;
}


template<class CloudType>
Foam::scalar Foam::ScalingCloud<CloudType>::escapedMass() const
{
    // KinematicCloud gives its function objects without const access
    scalar mass = 0;
    for (const auto& fo : const_cast<ScalingCloud&>(*this).functions())
    {
        if (isA<EscapeAccounting<CloudType>>(fo))
        {
            mass +=
                refCast<const EscapeAccounting<CloudType>>(fo).escapedMass();
        }
    }
    return mass;
}


template<class CloudType>
const Foam::volScalarField& Foam::ScalingCloud<CloudType>::solidsFraction()
{
    tmp<volScalarField> theta(solidsFractionModel_->solidsFraction());
    if (!solidsFraction_.valid())
    {
        solidsFraction_.reset
        (
            new volScalarField
            (
                IOobject
                (
                    this->name() + ":solidsFraction",
                    this->mesh().time().timeName(),
                    this->mesh(),
                    IOobject::NO_READ,
                    IOobject::NO_WRITE
                ),
                theta()
            )
        );
    }
    else
    {
        *solidsFraction_ == theta();
    }
    return *solidsFraction_;
}


template<class CloudType>
void Foam::ScalingCloud<CloudType>::postEvolve()
{
    CloudType::postEvolve();

    if
    (
        !scalingReported_
     && returnReduce(this->size(), sumOp<label>()) > 0
    )
    {
        scalingModel_->report();
        scalingReported_ = true;
    }
}


// ************************************************************************* //
