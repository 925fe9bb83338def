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

#include "TrackingLimit.H"
#include "solvedCellSize.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::TrackingLimit<CloudType>::TrackingLimit(CloudType& owner)
:
    CloudFunctionObject<CloudType>
    (
        owner.subModelProperties(),
        owner,
        typeName,
        typeName
    ),
    maxCells_
    (
        owner.particleProperties().subDict("solution")
       .template getOrDefault<label>("maxCellsPerStep", 10000)
    ),
    parcel_(nullptr),
    faces_(0),
    removed_(0),
    first_()
{
    if (maxCells_ < 1)
    {
        FatalIOErrorInFunction(owner.particleProperties().subDict("solution"))
            << "maxCellsPerStep " << maxCells_ << ": the most cells a"
            << " parcel may cross in one step, a whole number >= 1"
            << exit(FatalIOError);
    }
}


template<class CloudType>
Foam::TrackingLimit<CloudType>::TrackingLimit
(
    const TrackingLimit<CloudType>& tl
)
:
    CloudFunctionObject<CloudType>(tl),
    maxCells_(tl.maxCells_),
    parcel_(nullptr),
    faces_(0),
    removed_(tl.removed_),
    first_(tl.first_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::TrackingLimit<CloudType>::preEvolve()
{
    parcel_ = nullptr;
    faces_ = 0;
}


template<class CloudType>
void Foam::TrackingLimit<CloudType>::postFace
(
    const typename CloudType::parcelType& p,
    bool& keepParticle
)
{
    if (&p != parcel_)
    {
        parcel_ = &p;
        faces_ = 0;
    }
    if (++faces_ <= maxCells_)
    {
        return;
    }

    const fvMesh& mesh = this->owner().mesh();
    const label celli = p.cell();
    OStringStream os;
    os  << "parcel " << p.origId() << " of processor " << p.origProc()
        << " crossed more than maxCellsPerStep " << maxCells_ << " cells in"
        << " one step (deltaT " << mesh.time().deltaTValue() << " s) at time "
        << mesh.time().timeName() << ", at " << p.position()
        << " with velocity " << p.U() << " m/s, n_p " << p.nParticle()
        << ", d_p " << p.d() << " m, cells of "
        << solvedCellSize(mesh, celli) << " m; the gas velocity there is "
        << this->owner().U()[celli] << " m/s";

    WarningInFunction
        << "The tracking ran away: " << os.str().c_str() << ". The parcel"
        << " is removed; the divergence guard (if loaded) stops the run."
        << endl;

    if (first_.empty())
    {
        first_ = os.str();
    }
    ++removed_;
    keepParticle = false;
    parcel_ = nullptr;
}


// ************************************************************************* //
