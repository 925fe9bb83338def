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

#include "EscapeAccounting.H"
#include "patchInteractionDataList.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::boolList Foam::EscapeAccounting<CloudType>::escapePatches() const
{
    const polyBoundaryMesh& patches = this->owner().mesh().boundaryMesh();
    boolList escape(patches.size(), false);

    const dictionary& subModels = this->owner().subModelProperties();
    const word model =
        subModels.getOrDefault<word>("patchInteractionModel", "none");
    const dictionary& coeffs = subModels.subOrEmptyDict(model + "Coeffs");

    if (model == "localInteraction" && coeffs.found("patches"))
    {
        // OpenFOAM's own matching of the entries to patches
        const patchInteractionDataList data(this->owner().mesh(), coeffs);
        forAll(patches, patchi)
        {
            const label i = data.applyToPatch(patchi);
            escape[patchi] =
                (i >= 0 && data[i].interactionTypeName() == "escape");
        }
    }
    else if
    (
        model == "standardWallInteraction"
     && coeffs.getOrDefault<word>("type", word::null) == "escape"
    )
    {
        forAll(patches, patchi)
        {
            escape[patchi] = isA<wallPolyPatch>(patches[patchi]);
        }
    }
    return escape;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::EscapeAccounting<CloudType>::EscapeAccounting(CloudType& owner)
:
    CloudFunctionObject<CloudType>
    (
        owner.subModelProperties(),
        owner,
        typeName,
        typeName
    ),
    escape_(escapePatches()),
    escapedMass_(0)
{}


template<class CloudType>
Foam::EscapeAccounting<CloudType>::EscapeAccounting
(
    const EscapeAccounting<CloudType>& ea
)
:
    CloudFunctionObject<CloudType>(ea),
    escape_(ea.escape_),
    escapedMass_(ea.escapedMass_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::EscapeAccounting<CloudType>::postPatch
(
    const typename CloudType::parcelType& p,
    const polyPatch& pp,
    bool&
)
{
    if (pp.index() < escape_.size() && escape_[pp.index()])
    {
        escapedMass_ += p.nParticle()*p.mass();
    }
}


// ************************************************************************* //
