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

#include "divergenceGuard.H"
#include "packingLimit.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::divergenceGuard::divergenceGuard
(
    const fvMesh& mesh,
    const CloudType& cloud
)
:
    mesh_(mesh),
    dict_(mesh.time().controlDict().subOrEmptyDict("divergenceGuard")),
    active_(dict_.getOrDefault<Switch>("active", true)),
    maxCourant_(readPositive("maxCourant", 10)),
    packingLimit_
    (
        dict_.getOrDefault<scalar>
        (
            "packingLimit",
            Foam::packingLimit(cloud.subModelProperties(), 1)
        )
    ),
    packingTolerance_
    (
        dict_.getOrDefault<scalar>
        (
            "packingTolerance",
            defaultPackingTolerance(cloud.subModelProperties())
        )
    ),
    packingTime_(dict_.getOrDefault<scalar>("packingTime", 0.05)),
    maxMassLoss_(dict_.getOrDefault<scalar>("maxMassLoss", 0.01)),
    requireParcels_(dict_.getOrDefault<Switch>("requireParcels", true)),
    checked_(false),
    overPackedSince_(-1),
    massMax_(0),
    massBase_(0),
    massBaseSet_(false),
    alphaMaxSeen_(0),
    CoMaxSeen_(0),
    stencilSize_(stencilSizes())
{
    if (!(packingLimit_ > 0 && packingLimit_ <= 1))
    {
        FatalIOErrorInFunction(dict_)
            << "packingLimit " << packingLimit_
            << ": a solids volume fraction in (0, 1]" << exit(FatalIOError);
    }
    if (!(packingTolerance_ >= 0) || !(packingTime_ >= 0))
    {
        FatalIOErrorInFunction(dict_)
            << "packingTolerance " << packingTolerance_ << " and packingTime "
            << packingTime_ << ": both must be >= 0" << exit(FatalIOError);
    }
    if (!(maxMassLoss_ >= 0 && maxMassLoss_ < 1))
    {
        FatalIOErrorInFunction(dict_)
            << "maxMassLoss " << maxMassLoss_
            << ": a fraction of the solid mass in [0, 1)"
            << exit(FatalIOError);
    }

    if (active_)
    {
        Info<< "divergenceGuard: stops the run if a field is not finite,"
            << " the gas Courant number exceeds " << maxCourant_
            << ", eps_s (smoothed) exceeds " << packingLimit_
            << " + " << packingTolerance_ << " for " << packingTime_
            << " s, or more than " << 100*maxMassLoss_
            << "% of the solid mass vanishes (not through an escape patch)"
            << nl << endl;
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::string Foam::divergenceGuard::parcelFill(const CloudType& cloud) const
{
    // The parcel that fills most of its cell
    scalar phiMax = -1;
    scalar np = 0, d = 0, size = 0;
    for (const auto& p : cloud)
    {
        const scalar phi = p.nParticle()*p.volume()/mesh_.V()[p.cell()];
        if (phi > phiMax)
        {
            phiMax = phi;
            np = p.nParticle();
            d = p.d();
            size = cellSize(p.cell());
        }
    }

    // The values of the rank with the largest fill
    const scalar phiGlobal = returnReduce(phiMax, maxOp<scalar>());
    if (phiGlobal < 0)
    {
        return "the cloud holds no parcels";
    }
    vector npdsize = (phiMax == phiGlobal) ? vector(np, d, size) : vector::zero;
    reduce(npdsize, maxOp<vector>());
    np = npdsize.x();
    d = npdsize.y();
    size = npdsize.z();

    OStringStream os;
    os  << "the fullest parcel (n_p " << np << ", d_p " << d
        << " m) fills phi_1 = " << phiGlobal << " of its cell; its size"
        << " k d_p = " << cbrt(np)*d << " m is " << cbrt(np)*d/size
        << " of the cell size " << size << " m."
        << ((phiGlobal > 0.2 || cbrt(np)*d > 0.5*size)
            ? " Parcels that large for the grid are the likely cause"
              " (phi_1 above about 0.2 was unstable here): lower n_p or"
              " coarsen the grid"
            : "");
    return os.str();
}


template<class CloudType>
Foam::scalar Foam::divergenceGuard::earliestInjection(const CloudType& cloud)
{
    scalar soi = GREAT;
    bool any = false;
    for (const auto& injector : cloud.injectors())
    {
        soi = min(soi, injector.timeStart());
        any = true;
    }
    return any ? soi : -GREAT;
}


template<class CloudType>
Foam::scalar Foam::divergenceGuard::massInjected(const CloudType& cloud)
{
    // Each model's total is already summed over the processors
    scalar mass = 0;
    for (const auto& injector : cloud.injectors())
    {
        mass += injector.massInjected();
    }
    return mass;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::divergenceGuard::check
(
    const CloudType& cloud,
    const volScalarField& theta,
    const volVectorField& U,
    const volScalarField& p,
    const scalar CoNum
)
{
    if (!active_)
    {
        return;
    }

    // Parcels once the earliest injection has run for a step (an
    // injection that starts later, as in OpenFOAM's cyclone tutorial, is
    // waited for)
    const scalar deltaT = mesh_.time().deltaTValue();
    if
    (
        !checked_ && requireParcels_
     && mesh_.time().value() >= earliestInjection(cloud) + deltaT*(1 - 1e-6)
    )
    {
        checked_ = true;
        if (returnReduce(cloud.size(), sumOp<label>()) == 0)
        {
            FatalErrorInFunction
                << "The cloud " << cloud.name() << " holds no parcels one"
                << " time step after its earliest injection started: its"
                << " injection models (the positionsFile of a"
                << " manualInjection) gave none. See "
                << cloud.particleProperties().name()
                << "/subModels/injectionModels, or set requireParcels false"
                << " in " << mesh_.time().controlDict().name()
                << "/divergenceGuard" << exit(FatalError);
        }
    }

    // Non-finite values: sums are NaN or infinite if any term is (and
    // summing does not trap as comparing a NaN would)
    scalar parcelSum = 0;
    scalar mass = 0;
    for (const auto& pcl : cloud)
    {
        parcelSum += cmptSum(cmptMag(pcl.U()));
        mass += pcl.nParticle()*pcl.mass();
    }
    reduce(parcelSum, sumOp<scalar>());
    reduce(mass, sumOp<scalar>());
    const scalar gasSum =
        cmptSum(gSum(cmptMag(U.primitiveField())))
      + gSum(mag(p.primitiveField()))
      + gSum(theta.primitiveField());

    if (!std::isfinite(gasSum) || !std::isfinite(parcelSum))
    {
        fail
        (
            word(std::isfinite(gasSum) ? "the parcel velocities" : "the gas")
          + " are not finite (NaN or infinity)",
            "The solution diverged: " + parcelFill(cloud)
          + " Otherwise reduce deltaT."
        );
    }

    // Every figure first, so that the status line can show them all
    CoMaxSeen_ = max(CoMaxSeen_, CoNum);

    // Over-packing, smoothed over each cell and its neighbours
    const tmp<scalarField> ts(smoothed(theta));
    const scalarField& s = ts();
    const label celli = s.size() ? findMax(s) : -1;
    const scalar sLocal = (celli >= 0) ? s[celli] : 0;
    const scalar sMax = returnReduce(sLocal, maxOp<scalar>());
    alphaMaxSeen_ = max(alphaMaxSeen_, sMax);

    const scalar now = mesh_.time().value();
    if (sMax <= packingLimit_ + packingTolerance_)
    {
        overPackedSince_ = -1;
    }
    else if (overPackedSince_ < 0)
    {
        overPackedSince_ = now - mesh_.time().deltaTValue();
    }
    const bool overPacked =
        overPackedSince_ >= 0 && now - overPackedSince_ > packingTime_;

    // Solid mass that vanished: the cloud against what the injections
    // added less what left through escape patches
    const scalar injected = massInjected(cloud);
    const scalar escaped = returnReduce(cloud.escapedMass(), sumOp<scalar>());
    if (!massBaseSet_)
    {
        massBase_ = mass - injected + escaped;
        massBaseSet_ = true;
    }
    const scalar expected = massBase_ + injected - escaped;
    massMax_ = max(massMax_, max(mass, expected));
    const scalar lost = expected - mass;
    const bool massLost = massMax_ > 0 && lost > maxMassLoss_*massMax_;

    if (mesh_.time().writeTime() || CoNum > maxCourant_ || overPacked
     || massLost)
    {
        Info<< "divergenceGuard: smoothed eps_s max " << sMax
            << " (largest so far " << alphaMaxSeen_ << "), gas Courant number"
            << " largest so far " << CoMaxSeen_ << "; solid mass "
            << mass << " kg (" << 100*mass/max(massMax_, VSMALL)
            << "% of the most held; escaped " << escaped << " kg)" << nl
            << endl;
    }

    if (CoNum > maxCourant_)
    {
        OStringStream os;
        os  << "the gas Courant number " << CoNum << " exceeds maxCourant "
            << maxCourant_;
        fail
        (
            os.str(),
            "The gas velocity ran away: reduce deltaT, or " + parcelFill(cloud)
        );
    }

    if (overPacked)
    {
        const bool here = (celli >= 0 && sLocal == sMax);
        vector centre = here ? mesh_.C()[celli] : vector::uniform(-GREAT);
        reduce(centre, maxOp<vector>());

        OStringStream os;
        os  << "the solids volume fraction (averaged over a cell and its"
            << " face neighbours) has stayed above packingLimit "
            << packingLimit_ << " + packingTolerance " << packingTolerance_
            << " since time " << overPackedSince_ << " (longer than"
            << " packingTime " << packingTime_ << " s): eps_s = " << sMax
            << " at " << centre;
        fail
        (
            os.str(),
            "Over-packing that the packing model cannot undo: "
          + parcelFill(cloud)
        );
    }

    if (massLost)
    {
        OStringStream os;
        os  << "the solid mass " << mass << " kg is " << lost << " kg ("
            << 100*lost/massMax_ << "% of the most the cloud held) below"
            << " what the injection models added less what left through"
            << " escape patches (" << expected << " kg; escaped "
            << escaped << " kg), more than maxMassLoss " << maxMassLoss_
            << "; parcels " << returnReduce(cloud.size(), sumOp<label>());
        fail
        (
            os.str(),
            "Parcels left through a patch that the patchInteraction model"
            " does not declare an escape (OpenFOAM removes parcels that hit"
            " a non-wall patch under standardWallInteraction or none), or"
            " were lost in the tracking. Declare open boundaries escape"
            " (localInteraction) or make them rebound."
        );
    }
}


// ************************************************************************* //
