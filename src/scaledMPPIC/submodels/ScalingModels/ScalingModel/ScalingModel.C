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
    const auto& mesh = this->owner().mesh();
    const scalarField& V = mesh.V();

    // In-plane cell size: the cube root of the volume in 3-D; in a
    // pseudo-2-D case (one cell deep) the square root of the cell's area
    const label nD = mesh.nGeometricD();
    const vector span = mesh.bounds().span();
    scalar depth = 1;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (mesh.geometricD()[d] < 0)
        {
            depth *= span[d];
        }
    }

    auto cellSize = [&](const label celli)
    {
        return (nD == 3) ? cbrt(V[celli]) : pow(V[celli]/depth, 1.0/nD);
    };

    scalar hMin = GREAT;
    forAll(V, celli)
    {
        hMin = min(hMin, cellSize(celli));
    }

    scalar npMin = GREAT, npMax = -GREAT;
    scalar dCGMin = GREAT, dCGMax = -GREAT;
    scalar dCGbyH = 0, phi1 = 0;
    for (const auto& p : this->owner())
    {
        const scalar np = p.nParticle();
        const scalar dCG = k(np)*p.d();
        npMin = min(npMin, np);
        npMax = max(npMax, np);
        dCGMin = min(dCGMin, dCG);
        dCGMax = max(dCGMax, dCG);
        dCGbyH = max(dCGbyH, dCG/cellSize(p.cell()));
        phi1 = max(phi1, np*p.volume()/V[p.cell()]);
    }
    reduce(npMin, minOp<scalar>());
    reduce(npMax, maxOp<scalar>());
    reduce(dCGMin, minOp<scalar>());
    reduce(dCGMax, maxOp<scalar>());
    reduce(dCGbyH, maxOp<scalar>());
    reduce(phi1, maxOp<scalar>());
    reduce(hMin, minOp<scalar>());

    const label nParcels =
        returnReduce(this->owner().size(), sumOp<label>());

    Info<< nl << "Parcel scaling (" << typeName << " " << this->modelType()
        << ", inter-particle force times 1/k^" << exponent() << ")" << nl;

    if (nParcels == 0)
    {
        Info<< "    no parcels yet" << nl << endl;
        return;
    }

    Info<< "    parcels                          = " << nParcels << nl
        << "    n_p                              = " << npMin
        << " .. " << npMax << nl
        << "    k = n_p^(1/3)                    = " << k(npMin)
        << " .. " << k(npMax) << nl
        << "    factor 1/k^m                     = " << factor(npMax)
        << " .. " << factor(npMin) << nl
        << "    equivalent diameter k d_p (m)    = " << dCGMin
        << " .. " << dCGMax << nl
        << "    smallest cell size (m)           = " << hMin << nl
        << "    largest k d_p / cell size        = " << dCGbyH << nl
        << "    largest fill of one parcel phi_1 = " << phi1 << nl;

    // Measured with the stock solver (DESIGN section 3): phi_1 ~ 0.4 blew up
    // within 0.05 s, phi_1 <~ 0.1 ran; the paper's largest stable n_p gave
    // phi_1 ~ 0.15-0.18 and k d_p ~ 0.7 of the cell.
    const scalar phi1Limit = 0.2;
    if (dCGbyH >= 1)
    {
        Info<< "    WARNING: a parcel's equivalent diameter k d_p reaches"
            << " the cell size: the classic MP-PIC diverges here (paper"
            << " section 5.2). Use fewer particles per parcel or larger"
            << " cells." << nl;
    }
    if (phi1 > phi1Limit)
    {
        Info<< "    WARNING: one parcel fills " << phi1 << " of its cell"
            << " (above " << phi1Limit << "): runs with phi_1 ~ 0.4 blew"
            << " up within 0.05 s. Use fewer particles per parcel." << nl;
    }
    Info<< endl;
}


// ************************************************************************* //
