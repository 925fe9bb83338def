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
    )
{}


template<class CloudType>
Foam::ScalingCloud<CloudType>::ScalingCloud
(
    ScalingCloud<CloudType>& c,
    const word& name
)
:
    CloudType(c, name),
    scalingModel_(c.scalingModel_->clone())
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
    scalingModel_(nullptr)
{}


// ************************************************************************* //
