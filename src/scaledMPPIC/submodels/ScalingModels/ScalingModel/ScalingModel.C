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

#include "ScalingModel.H"
#include "mathematicalConstants.H"
#include "parcelFill.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ScalingModel<CloudType>::ScalingModel
(
    const dictionary& dict,
    CloudType& owner,
    const word& type
)
:
    // Named form: the coefficients of a type, if any, are the type's own
    // <type>Coeffs sub-dictionary, read by that type
    CloudSubModelBase<CloudType>(typeName, owner, dict, typeName, type)
{}


template<class CloudType>
Foam::ScalingModel<CloudType>::ScalingModel(const ScalingModel<CloudType>& sm)
:
    CloudSubModelBase<CloudType>(sm)
{}


// * * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

template<class CloudType>
Foam::autoPtr<Foam::ScalingModel<CloudType>>
Foam::ScalingModel<CloudType>::New
(
    const dictionary& dict,
    CloudType& owner
)
{
    // No default: a classic and a scaled run must never be confused
    if (!dict.found(typeName))
    {
        FatalIOErrorInFunction(dict)
            << "Missing keyword " << typeName << " in the cloud's subModels"
            << nl;
        whereToLook(FatalIOError, dict);
        FatalIOError
            << "    It selects how the inter-particle force on a parcel"
            << " scales with its n_p." << nl
            << "Valid " << typeName << " types:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const word modelType(dict.get<word>(typeName));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << typeName << " type " << modelType
            << " in the cloud's subModels" << nl;
        whereToLook(FatalIOError, dict);
        FatalIOError
            << nl
            << "Valid " << typeName << " types:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    Info<< "Selecting " << typeName << " " << modelType << endl;

    return autoPtr<ScalingModel<CloudType>>(cstrIter()(dict, owner));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::tmp<Foam::scalarField> Foam::ScalingModel<CloudType>::cellFactor() const
{
    const label nCells = this->owner().mesh().nCells();
    auto tfactor = tmp<scalarField>::New(nCells, 1.0);

    if (exponent() == 0)
    {
        return tfactor;
    }

    scalarField& factorSum = tfactor.ref();
    factorSum = 0;
    scalarField volumeSum(nCells, Zero);

    for (const auto& p : this->owner())
    {
        const scalar v = p.nParticle()*p.volume();
        factorSum[p.cell()] += v*factor(p.nParticle());
        volumeSum[p.cell()] += v;
    }

    forAll(factorSum, celli)
    {
        factorSum[celli] =
            (volumeSum[celli] > 0) ? factorSum[celli]/volumeSum[celli] : 1.0;
    }

    return tfactor;
}


template<class CloudType>
void Foam::ScalingModel<CloudType>::report() const
{
    scalar npMin = GREAT, npMax = -GREAT;
    scalar dCGMin = GREAT, dCGMax = -GREAT;
    for (const auto& p : this->owner())
    {
        const scalar np = p.nParticle();
        npMin = min(npMin, np);
        npMax = max(npMax, np);
        dCGMin = min(dCGMin, k(np)*p.d());
        dCGMax = max(dCGMax, k(np)*p.d());
    }
    reduce(npMin, minOp<scalar>());
    reduce(npMax, maxOp<scalar>());
    reduce(dCGMin, minOp<scalar>());
    reduce(dCGMax, maxOp<scalar>());

    const parcelFill fill(this->owner());
    const scalar hMin = smallestSolvedCellSize(this->owner().mesh());

    Info<< nl << "Parcel scaling (" << typeName << " " << this->modelType()
        << ", inter-particle force times 1/k^" << exponent() << ")" << nl;

    if (fill.nParcels == 0)
    {
        Info<< "    no parcels yet" << nl << endl;
        return;
    }

    Info<< "    parcels                          = " << fill.nParcels << nl
        << "    n_p                              = " << npMin
        << " .. " << npMax << nl
        << "    k = n_p^(1/3)                    = " << k(npMin)
        << " .. " << k(npMax) << nl
        << "    factor 1/k^m                     = " << factor(npMax)
        << " .. " << factor(npMin) << nl
        << "    equivalent diameter k d_p (m)    = " << dCGMin
        << " .. " << dCGMax << nl
        << "    smallest cell size (m)           = " << hMin << nl
        << "    largest k d_p / cell size        = "
        << fill.largestSizeRatio << nl
        << "    largest fill of one parcel phi_1 = " << fill.phi1 << nl
        << "    parcels per occupied cell (mean) = " << fill.parcelsPerCell
        << nl;

    if (fill.largestSizeRatio >= 1)
    {
        Info<< "    WARNING: a parcel's equivalent diameter k d_p reaches"
            << " the cell size: the classic MP-PIC diverges here (paper"
            << " section 5.2). Use fewer particles per parcel or larger"
            << " cells." << nl;
    }
    if (fill.phi1 > parcelFill::unstableFill)
    {
        // Foam::name: 6 digits, whatever the case's writePrecision
        Info<< "    WARNING: one parcel fills " << Foam::name(fill.phi1)
            << " of its cell (above " << Foam::name(parcelFill::unstableFill)
            << ", the supported range): what happens beyond it is in"
            << " doc/physics.md section 5. Use fewer particles per parcel"
            << " or larger cells." << nl;
    }
    Info<< endl;
}


// ************************************************************************* //
