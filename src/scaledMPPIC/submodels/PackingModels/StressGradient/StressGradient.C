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

#include "StressGradient.H"
#include "ScaledParticleStress.H"
#include "IOmanip.H"
#include "cloudAverages.H"
#include "solvedCellSize.H"
#include "meshTools.H"
#include "dualMeshVolumes.H"
#include "polyMeshTetDecomposition.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::PackingModels::StressGradient<CloudType>::StressGradient
(
    const dictionary& dict,
    CloudType& owner
)
:
    PackingModel<CloudType>(dict, owner, typeName),
    maxStressCourant_(0),
    cellSize_(smallestSolvedCellSize(owner.mesh())),
    alphaExact_(0),
    holdTolerance_(0),
    holdDeltaT_(VGREAT),
    maxDeltaT_(VGREAT),
    slope_(0),
    factors_(),
    binned_(false),
    alphaStar_(),
    volumeAverage_(nullptr),
    stressAverage_(),
    excessAverage_(),
    conservative_(false),
    tets_(),
    stressForce_(),
    excessForce_(),
    loggedDeltaT_(-1),
    loggedFactors_()
{
    const dictionary& coeffs = this->coeffDict();
    const dictionary& stressDict =
        coeffs.subDict(ParticleStressModel::typeName);
    ScaledParticleStress::checkPackingLimit(stressDict);

    if (coeffs.found("alphaLinear"))
    {
        FatalIOErrorInFunction(coeffs)
            << "alphaLinear is no longer an entry of stressGradientCoeffs:"
            << " the stress is continued where its stress-wave Courant"
            << " number reaches maxStressCourant (in (0, 1], e.g. 0.5)."
            << " Replace alphaLinear by maxStressCourant."
            << exit(FatalIOError);
    }

    maxStressCourant_ = coeffs.get<scalar>("maxStressCourant");
    if (!(maxStressCourant_ > 0 && maxStressCourant_ <= 1))
    {
        FatalIOErrorInFunction(coeffs)
            << setprecision(6) << "maxStressCourant " << maxStressCourant_
            << ": the largest c deltaT/h of the stress waves must lie in"
            << " (0, 1]" << exit(FatalIOError);
    }

    const scalar alphaPacked = stressDict.get<scalar>("alphaPacked");
    alphaExact_ = coeffs.getOrDefault<scalar>("alphaExact", alphaPacked - 0.02);
    if (!(alphaExact_ > 0 && alphaExact_ < alphaPacked))
    {
        FatalIOErrorInFunction(coeffs)
            << setprecision(6) << "alphaExact " << alphaExact_
            << ": the solids fraction up to which the adaptive step keeps"
            << " the stress exact must lie in (0, alphaPacked = "
            << alphaPacked << ")" << exit(FatalIOError);
    }

    holdTolerance_ = coeffs.getOrDefault<scalar>("holdTolerance", 0.02);
    if (!(holdTolerance_ > 0 && holdTolerance_ < 1))
    {
        FatalIOErrorInFunction(coeffs)
            << setprecision(6) << "holdTolerance " << holdTolerance_
            << ": the compression of a packed cell under its own weight"
            << " that the adaptive step allows, in (0, 1)"
            << exit(FatalIOError);
    }
    const scalar g = mag(owner.g().value());
    if (g > 0)
    {
        holdDeltaT_ =
            maxStressCourant_
           *sqrt(holdTolerance_*cellSize_/(alphaPacked*g));
    }
    maxDeltaT_ = holdDeltaT_;   // known before the parcels are

    const word correction =
        coeffs.getOrDefault<word>("correction", "interpolated");
    if (correction != "interpolated" && correction != "conservative")
    {
        FatalIOErrorInFunction(coeffs)
            << "correction " << correction << ": unknown; the parcels get"
            << " the stress force either interpolated (the default) or"
            << " conservative (the transpose of the dual deposition)"
            << exit(FatalIOError);
    }
    conservative_ = (correction == "conservative");
    if (conservative_)
    {
        const dictionary& solution = owner.solution().dict();
        const word averaging = solution.get<word>("averagingMethod");
        if (averaging != "dual" && averaging != "dualCached")
        {
            FatalIOErrorInFunction(solution)
                << "averagingMethod " << averaging << ": the conservative"
                << " correction of stressGradient distributes the force"
                << " on the nodes of the dual averaging; use dualCached"
                << " or dual" << exit(FatalIOError);
        }
    }

    Info<< "    stressGradient: stress continued where c deltaT/h reaches "
        << maxStressCourant_ << ", h = " << cellSize_ << " m (smallest cell"
        << " in the solved directions); an adaptive step keeps it exact up"
        << " to eps_s " << alphaExact_ << " and holds a packed cell within "
        << holdTolerance_ << " (deltaT <= " << holdDeltaT_ << " s); "
        << (conservative_ ? "conservative" : "interpolated")
        << " corrections" << endl;
}


template<class CloudType>
Foam::PackingModels::StressGradient<CloudType>::StressGradient
(
    const StressGradient<CloudType>& cm
)
:
    PackingModel<CloudType>(cm),
    maxStressCourant_(cm.maxStressCourant_),
    cellSize_(cm.cellSize_),
    alphaExact_(cm.alphaExact_),
    holdTolerance_(cm.holdTolerance_),
    holdDeltaT_(cm.holdDeltaT_),
    maxDeltaT_(cm.maxDeltaT_),
    slope_(cm.slope_),
    factors_(cm.factors_),
    binned_(cm.binned_),
    alphaStar_(cm.alphaStar_),
    volumeAverage_(cm.volumeAverage_),
    stressAverage_(),
    excessAverage_(),
    conservative_(cm.conservative_),
    tets_(cm.tets_),
    stressForce_(),
    excessForce_(),
    loggedDeltaT_(cm.loggedDeltaT_),
    loggedFactors_(cm.loggedFactors_)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::PackingModels::StressGradient<CloudType>::collectFactors()
{
    const auto& scaling = this->owner().scalingModel();

    // This processor's distinct factors (stop counting past nBins)
    DynamicList<scalar> local;
    scalar fMin = GREAT, fMax = -GREAT;
    for (const auto& p : this->owner())
    {
        const scalar f = scaling.factor(p.nParticle());
        fMin = min(fMin, f);
        fMax = max(fMax, f);
        if (local.size() <= nBins && !local.found(f))
        {
            local.append(f);
        }
    }
    reduce(fMin, minOp<scalar>());
    reduce(fMax, maxOp<scalar>());

    // All processors' factors, so that the fields agree across them
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local;
    Pstream::gatherList(all);
    Pstream::scatterList(all);

    DynamicList<scalar> distinct;
    for (const scalarList& fs : all)
    {
        for (const scalar f : fs)
        {
            if (!distinct.found(f))
            {
                distinct.append(f);
            }
        }
    }

    binned_ = distinct.size() > nBins;
    if (!binned_)
    {
        sort(distinct);
        factors_ = distinct;
        return;
    }

    // Logarithmic bins over [fMin, fMax]; each holds its upper edge
    factors_.setSize(nBins);
    const scalar r = pow(fMax/fMin, 1.0/nBins);
    forAll(factors_, b)
    {
        factors_[b] = (b == nBins - 1) ? fMax : fMin*pow(r, b + 1);
    }
}


template<class CloudType>
Foam::label Foam::PackingModels::StressGradient<CloudType>::factorIndex
(
    const scalar factor
) const
{
    if (binned_)
    {
        // The first bin whose upper edge is not below the factor
        forAll(factors_, b)
        {
            if (factor <= factors_[b]*(1 + 1e-12))
            {
                return b;
            }
        }
        return factors_.size() - 1;
    }

    // The nearest of the distinct factors (exact for the parcels seen)
    label best = 0;
    forAll(factors_, i)
    {
        if (mag(factors_[i] - factor) < mag(factors_[best] - factor))
        {
            best = i;
        }
    }
    return best;
}


template<class CloudType>
Foam::autoPtr
<
    typename Foam::PackingModels::StressGradient<CloudType>::nodalForce
>
Foam::PackingModels::StressGradient<CloudType>::nodalForces
(
    const AveragingMethod<scalar>& field
)
{
    const fvMesh& mesh = this->owner().mesh();
    if (tets_.empty())
    {
        DynamicList<tetIndices> tets(12*mesh.nCells());
        forAll(mesh.cells(), celli)
        {
            tets.append
            (
                polyMeshTetDecomposition::cellTetIndices(mesh, celli)
            );
        }
        tets_.transfer(tets);
    }

    autoPtr<nodalForce> tforce(new nodalForce);
    vectorField& cells = tforce->cells;
    vectorField& points = tforce->points;
    cells.setSize(mesh.nCells(), Zero);
    points.setSize(mesh.nPoints(), Zero);

    // Each tetrahedron's force V_t grad(field) goes to the solids at its
    // four nodes, in proportion to their solids fraction: node n gets
    // V_t grad(field) eps_s,n/sum_m eps_s,m. (Equal quarters would give a
    // node without solids a share that no parcel takes.) Per unit solids
    // volume of the node, V_n eps_s,n, that is V_t grad(field)/(V_n sum_m
    // eps_s,m), summed here over the node's tetrahedra.
    const scalarField& alphaCell = (*volumeAverage_)[0];
    const scalarField& alphaPoint = (*volumeAverage_)[1];
    const barycentric centre(0.25, 0.25, 0.25, 0.25);   // unused by Dual
    for (const tetIndices& tetIs : tets_)
    {
        const label celli = tetIs.cell();
        const triFace triIs(tetIs.faceTriIs(mesh));
        const scalar solids =
            alphaCell[celli] + alphaPoint[triIs[0]] + alphaPoint[triIs[1]]
          + alphaPoint[triIs[2]];
        if (solids < VSMALL)
        {
            continue;       // no solids: the stress is zero at its nodes
        }

        vector grad = field.interpolateGrad(centre, tetIs);
        meshTools::constrainDirection(mesh, mesh.solutionD(), grad);
        grad *= tetIs.tet(mesh).mag()/solids;

        cells[celli] += grad;
        for (label k = 0; k < 3; ++k)
        {
            points[triIs[k]] += grad;
        }
    }
    mesh.globalData().syncPointData
    (
        points,
        plusEqOp<vector>(),
        mapDistribute::transform()
    );

    // Over the node volumes of the dual averaging: a quarter of the cell
    // volume, a quarter of the point's dual volume
    cells /= 0.25*mesh.V();
    points /= 0.25*dualMeshVolumes::New(mesh).volumeDual();
    return tforce;
}


template<class CloudType>
Foam::vector Foam::PackingModels::StressGradient<CloudType>::share
(
    const nodalForce& force,
    const barycentric& w,
    const tetIndices& tetIs
) const
{
    const triFace triIs(tetIs.faceTriIs(this->owner().mesh()));
    return
        w[0]*force.cells[tetIs.cell()]
      + w[1]*force.points[triIs[0]]
      + w[2]*force.points[triIs[1]]
      + w[3]*force.points[triIs[2]];
}


template<class CloudType>
void Foam::PackingModels::StressGradient<CloudType>::logContinuation
(
    const scalar deltaT
)
{
    // An adaptive step changes a little every step: log a change of 10%
    if
    (
        mag(deltaT - loggedDeltaT_) <= 0.1*loggedDeltaT_
     && factors_ == loggedFactors_
    )
    {
        return;
    }
    loggedDeltaT_ = deltaT;
    loggedFactors_ = factors_;

    Info<< "    stressGradient: deltaT " << deltaT << ", slope above the"
        << " continuation rho_p (Co h/deltaT)^2 = " << slope_
        << "; an adaptive step below " << maxDeltaT_ << " keeps it exact"
        << " up to eps_s " << alphaExact_ << " and holds a packed cell"
        << nl;
    forAll(factors_, i)
    {
        Info<< "        1/k^m " << factors_[i]
            << (binned_ ? " (bin's largest)" : "")
            << ": stress continued above eps_s " << alphaStar_[i] << nl;
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::PackingModels::StressGradient<CloudType>::stressSlope
(
    const scalar alpha
) const
{
    const scalarField one(1, 1.0), zero(1, 0.0);
    return
        this->particleStressModel_->dTaudTheta
        (
            scalarField(1, alpha), one, zero
        )()[0];
}


template<class CloudType>
Foam::scalar
Foam::PackingModels::StressGradient<CloudType>::continuationPoint
(
    const scalar factor,
    const scalar slope
) const
{
    // f dtau/dalpha grows with alpha (Eq. 26): bisect for where it reaches
    // the slope. dtau/dalpha divides by alpha, so start just above zero.
    auto fSlope = [&](const scalar a)
    {
        return factor*stressSlope(a);
    };

    scalar lo = 1e-6, hi = this->particleStressModel_->alphaPacked();
    if (fSlope(lo) >= slope)
    {
        return lo;
    }
    if (fSlope(hi) <= slope)
    {
        return hi;
    }
    for (label iter = 0; iter < 60; ++iter)
    {
        const scalar mid = 0.5*(lo + hi);
        (fSlope(mid) < slope ? lo : hi) = mid;
    }
    return lo;
}


template<class CloudType>
Foam::tmp<Foam::Field<Foam::scalar>>
Foam::PackingModels::StressGradient<CloudType>::scaledStress
(
    const Field<scalar>& alpha,
    const scalar factor,
    const scalar slope
) const
{
    const scalar aStar = continuationPoint(factor, slope);
    const scalarField rho(alpha.size(), 1.0), uSqr(alpha.size(), 0.0);
    return
        factor*this->particleStressModel_->tau(min(alpha, aStar), rho, uSqr)
      + slope*max(alpha - aStar, scalar(0));
}


template<class CloudType>
void Foam::PackingModels::StressGradient<CloudType>::cacheFields
(
    const bool store
)
{
    PackingModel<CloudType>::cacheFields(store);

    stressAverage_.clear();
    excessAverage_.clear();
    stressForce_.clear();
    excessForce_.clear();
    if (!store)
    {
        volumeAverage_ = nullptr;
        return;
    }

    const CloudType& cloud = this->owner();
    volumeAverage_ = &cloudAverage<scalar>(cloud, "volumeAverage");
    const auto& rhoAverage = cloudAverage<scalar>(cloud, "rhoAverage");
    const auto& uSqrAverage = cloudAverage<scalar>(cloud, "uSqrAverage");

    collectFactors();
    if (factors_.empty())
    {
        return;
    }

    // The slope at which c deltaT/h = maxStressCourant, for the lightest
    // parcels (the fastest waves)
    scalar rhoMin = GREAT;
    for (const auto& p : cloud)
    {
        rhoMin = min(rhoMin, p.rho());
    }
    reduce(rhoMin, minOp<scalar>());
    const scalar deltaT = cloud.db().time().deltaTValue();
    slope_ = rhoMin*sqr(maxStressCourant_*cellSize_/deltaT);

    // The step at which the least scaled parcels' continuation point is
    // alphaExact: c = sqrt(f dtau/dalpha/rho_p) there
    const scalar c = sqrt(max(factors_)*stressSlope(alphaExact_)/rhoMin);
    maxDeltaT_ = min
    (
        (c > VSMALL) ? maxStressCourant_*cellSize_/c : VGREAT,
        holdDeltaT_
    );

    alphaStar_.setSize(factors_.size());
    stressAverage_.setSize(factors_.size());
    excessAverage_.setSize(factors_.size());
    forAll(factors_, i)
    {
        const scalar aStar = continuationPoint(factors_[i], slope_);
        alphaStar_[i] = aStar;

        stressAverage_.set
        (
            i,
            newCloudAverage<scalar>(cloud, "stressAverage" + Foam::name(i))
        );
        excessAverage_.set
        (
            i,
            newCloudAverage<scalar>(cloud, "stressExcess" + Foam::name(i))
        );

        // The averaging's values (cells, and points for dual averaging)
        AveragingMethod<scalar>& stress = stressAverage_[i];
        AveragingMethod<scalar>& excess = excessAverage_[i];
        forAll(stress, j)
        {
            const Field<scalar>& alpha = (*volumeAverage_)[j];
            stress[j] = this->particleStressModel_->tau
            (
                min(alpha, aStar),
                rhoAverage[j],
                uSqrAverage[j]
            );
            excess[j] = max(alpha - aStar, scalar(0));
        }
    }

    if (conservative_)
    {
        stressForce_.setSize(factors_.size());
        excessForce_.setSize(factors_.size());
        forAll(factors_, i)
        {
            stressForce_.set(i, nodalForces(stressAverage_[i]));
            excessForce_.set(i, nodalForces(excessAverage_[i]));
        }
    }

    logContinuation(deltaT);
}


template<class CloudType>
Foam::vector
Foam::PackingModels::StressGradient<CloudType>::velocityCorrection
(
    typename CloudType::parcelType& p,
    const scalar deltaT
) const
{
    const tetIndices tetIs(p.currentTetIndices());
    const scalar f = this->owner().scalingModel().factor(p.nParticle());
    const label i = factorIndex(f);

    if (conservative_)
    {
        // The parcel's share of its nodes' force, with the weights of its
        // deposit (nodalForces): 1/k^m of this parcel (Eq. 43) on the
        // stress, the step's slope on the excess
        const barycentric& w = p.coordinates();
        const vector force =
            f*share(stressForce_[i], w, tetIs)
          + slope_*share(excessForce_[i], w, tetIs);
        return -deltaT*force/p.rho();
    }

    // Bounded below: a parcel alone in dilute gas feels a vanishing stress
    const scalar alpha =
        max(volumeAverage_->interpolate(p.coordinates(), tetIs), 1e-3);

    // 1/k^m of this parcel: the scaled inter-particle force (Eq. 43) ...
    vector tauGrad =
        f*stressAverage_[i].interpolateGrad(p.coordinates(), tetIs);

    // ... and above its continuation point the slope that the step allows
    tauGrad +=
        slope_*excessAverage_[i].interpolateGrad(p.coordinates(), tetIs);

    // Only in the solved directions: on a one-cell-deep (pseudo-2D) mesh
    // the dual averages of the front and back points differ (a parcel
    // deposits on the points of its own tetrahedron), and the gradient
    // across the thin depth gave corrections of up to 1.6 m/s normal to
    // the plane on 2 cm cells, which carried parcels through the empty
    // front and back patches, where the tracking drops them
    const polyMesh& mesh = this->owner().mesh();
    meshTools::constrainDirection(mesh, mesh.solutionD(), tauGrad);

    return -deltaT*tauGrad/(p.rho()*alpha);
}


// ************************************************************************* //
