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

#include "SolidsFields.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::SolidsFields<CloudType>::makeFields()
{
    const fvMesh& mesh = this->owner().mesh();
    const word& cloudName = this->owner().name();

    alphas_.reset
    (
        new volScalarField
        (
            IOobject
            (
                cloudName + ":alphas",
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            mesh,
            dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        )
    );
    // the two fluxes: m/s, written with the case's fields
    const auto flux = [&](const word& name)
    {
        return new volVectorField
        (
            IOobject
            (
                cloudName + ":" + name,
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            mesh,
            dimensionedVector(dimVelocity, Zero),
            zeroGradientFvPatchVectorField::typeName
        );
    };
    alphasU_.reset(flux("alphasU"));
    alphasUDisplacement_.reset(flux("alphasUDisplacement"));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SolidsFields<CloudType>::SolidsFields
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    alphas_(nullptr),
    alphasU_(nullptr),
    alphasUDisplacement_(nullptr),
    moved_()
{}


template<class CloudType>
Foam::SolidsFields<CloudType>::SolidsFields(const SolidsFields<CloudType>& sf)
:
    CloudFunctionObject<CloudType>(sf),
    alphas_(nullptr),
    alphasU_(nullptr),
    alphasUDisplacement_(nullptr),
    moved_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SolidsFields<CloudType>::preEvolve()
{
    moved_.setSize(this->owner().mesh().nCells());
    moved_ = Zero;

    CloudFunctionObject<CloudType>::preEvolve();
}


template<class CloudType>
void Foam::SolidsFields<CloudType>::postMove
(
    typename CloudType::parcelType& p,
    const scalar dt,
    const point& position0,
    bool& keepParticle
)
{
    // Every track of the step (the linear one and the corrections) reports
    // its part of the move here; a move is counted in the cell it ends in
    moved_[p.cell()] += p.nParticle()*p.volume()*(p.position() - position0);

    CloudFunctionObject<CloudType>::postMove(p, dt, position0, keepParticle);
}


template<class CloudType>
void Foam::SolidsFields<CloudType>::postEvolve()
{
    if (!alphas_.valid())
    {
        makeFields();
    }

    scalarField& alphas = alphas_->primitiveFieldRef();
    vectorField& alphasU = alphasU_->primitiveFieldRef();
    alphas = Zero;
    alphasU = Zero;

    for (const auto& p : this->owner())
    {
        const scalar v = p.nParticle()*p.volume();
        alphas[p.cell()] += v;
        alphasU[p.cell()] += v*p.U();
    }

    const scalarField& V = this->owner().mesh().V();
    alphas /= V;
    alphasU /= V;
    alphas_->correctBoundaryConditions();
    alphasU_->correctBoundaryConditions();

    // moved_ was started in preEvolve, which the cloud calls every step
    alphasUDisplacement_->primitiveFieldRef() =
        moved_/(V*this->owner().mesh().time().deltaTValue());
    alphasUDisplacement_->correctBoundaryConditions();

    CloudFunctionObject<CloudType>::postEvolve();
}


// ************************************************************************* //
