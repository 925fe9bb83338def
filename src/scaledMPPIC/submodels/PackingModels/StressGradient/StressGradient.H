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
    Foam::PackingModels::StressGradient

Description
    The inter-particle force of the MP-PIC parcel equation (paper Eq. 25,
    43) applied to every parcel, as in the original MP-PIC of Snider:

        dU = -dt grad(tau_f)/(rho_p alpha),   tau_f = (1/k^m) tau
                                                  (paper Eq. 26, 35, 43)

    with the particle stress tau of a particle stress model (for example
    HarrisCrighton, paper Eq. 26) on the cloud's averaging, and f = 1/k^m of
    the parcel from the cloud's scaling model.

    Why not OpenFOAM's explicit model: that model corrects only parcels that
    move up the volume-fraction gradient and limits the correction by their
    own velocity, so its corrections do not sum to the stress force; in a
    bubbling bed their sum is a net downward force of 0.2-0.4 g that takes
    the drag beyond the bed weight and holds the bed still. Here every parcel
    gets its share of -grad(tau_f), interpolated at the parcel. While the
    parcels are small against the averaging the corrections sum to about the
    stress on the walls (measured on bubbling beds: +0.01 of the weight,
    upward, at phi_1 = n_p V_p/V_cell up to 0.1). They do not when a parcel
    fills a large share of a cell: their sum was a downward force of 0.2 of
    the weight at phi_1 0.25 and 0.64 at phi_1 0.5, which presses the bed
    onto its bottom (validation/report/packing.md).

    The packing limit. Eq. 26 diverges at alphaPacked, so a stress divided
    by k still stops the packing just below alphaPacked, only closer to it:
    near packing tau ~ 1/(alphaPacked - alpha), and k times the stress is
    reached k times closer. An explicit force with the slope f dtau/dalpha
    carries waves of speed

        c = sqrt(f dtau/dalpha / rho_p)

    and is stable while c deltaT stays below the cell size h. The time step
    pays for the stiffness: tau_f is the paper's f tau up to the solids
    fraction alpha*_f where c reaches maxStressCourant h/deltaT, and is
    continued above it with that slope,

        tau_f = f tau(alpha*_f) + rho_p (Co h/deltaT)^2 (alpha - alpha*_f)

    so that c deltaT/h never exceeds Co = maxStressCourant. The continuation
    point depends on f: since f dtau/dalpha grows like f/(alphaPacked -
    alpha)^2, alpha*_f is sqrt(k^m) times closer to alphaPacked for the
    scaled parcels, and the slope above it is the same for every k. A
    smaller deltaT moves alpha*_f towards alphaPacked (Eq. 26 itself as
    deltaT -> 0). Below alpha*_f the factor 1/k^m is exactly the paper's.
    (The previous form continued tau linearly above a fixed alphaLinear and
    then divided by k, so that its slope, and the stress of a dense cell,
    fell with k: a settled 2 cm column at k = 20 reached eps_s 0.72 and was
    still compacting, and bubbling bed 2 over-packed to 0.96 at k = 20.)

    h is the smallest cell size of the mesh in its solved directions, rho_p
    the smallest parcel density, and alpha*_f is found from the stress
    model's dtau/dalpha at that density and zero velocity variance (exact
    for HarrisCrighton, whose stress depends on alpha only). One pair of
    averaged fields (f-free stress up to alpha*, excess above it) is kept
    for each distinct factor of the cloud's parcels (all processors), up to
    16; with more, the factors share 16 logarithmic bins, each continued
    where its largest factor reaches the bound (so no parcel exceeds it).

    The adaptive time step (adjustTimeStep yes, cloudTimeStep) pays for the
    stiffness. The model allows the smaller of two steps:
    - exact: the step at which the continuation point of its least scaled
      parcels (the largest f) lies at alphaExact,
          deltaT_exact = Co h / sqrt(f dtau/dalpha(alphaExact) / rho_p),
      so that for every parcel the stress is Eq. 26's (times f) up to
      alphaExact at least (the weaker stress of scaled parcels allows a
      step sqrt(k^m) times larger);
    - hold: the step at which the continued stress still holds the weight
      of one packed cell, rho_p alphaPacked |g| h, within holdTolerance of
      its continuation point, slope >= rho_p alphaPacked |g| h/holdTolerance,
          deltaT_hold = Co sqrt(holdTolerance h / (alphaPacked |g|)),
      the same for every k. (Measured on bed 1 quick at n_p 1000: with the
      exact step alone, 1.9e-3 s on average, dense cells reached a smoothed
      eps_s of 0.72 and the time-averaged profile moved 2.4 times its
      noise; the fixed 1e-3 s, close to deltaT_hold, held 0.62.)
    With a fixed step the limits are only reported.

    How the force reaches the parcels (correction):
    - interpolated (default): the gradient of the averaged stress and the
      solids fraction are interpolated at the parcel, as above;
    - conservative: the transpose of the deposition, as in momentum-
      conserving PIC. The dual averaging deposits a parcel on the nodes n
      of its tetrahedron (cell centre and three points) with its
      barycentric weights w_pn, so that eps_s,n = sum_p w_pn n_p V_p/V_n
      (V_n a quarter of the cell or dual volume). The stress force on a
      tetrahedron t, V_t grad(tau_f), goes to the solids at its four nodes
      in proportion to their solids fraction, and each parcel gets the
      share of its volume in each node:

          dU = -dt/rho_p sum_n w_pn sum_(t at n) V_t grad(tau_f)_t
                                                 / (V_n sum_(m of t) eps_s,m)

      so that the parcels' corrections sum to sum_t V_t grad(tau_f)_t, the
      stress on the walls, however large a parcel is against its cell (with
      interpolated corrections the sum was -0.64 of the bed weight at
      phi_1 0.5). In a uniform region it is the interpolated correction.
      It needs the dual averaging (dual or dualCached). A lone parcel
      feels no force of its own deposit (with interpolated corrections a
      parcel of half a cell pushes itself at 1500 g: tested). Not
      recommended: on the reference bed it suppressed the bubbling at
      every n_p, n_p 1 included, and its parcels are agitated
      (validation/report/packing.md).

    The correction acts in the mesh's solved directions only (a pseudo-2D
    bed has no motion across its depth; OpenFOAM's explicit model, kept
    identical to the stock solver, does not constrain it).

Usage
    \verbatim
    subModels
    {
        scalingModel    similarity;
        packingModel    stressGradient;
        stressGradientCoeffs
        {
            particleStressModel
            {
                type        HarrisCrighton;
                alphaPacked 0.6;
                pSolid      10.0;
                beta        2.0;
                eps         1.0e-7;
            }
            maxStressCourant 0.5;   // c deltaT/h of the stress waves, (0, 1]
            alphaExact  0.58;       // adaptive step: Eq. 26 exact up to here
                                    // (default alphaPacked - 0.02)
            holdTolerance 0.02;     // adaptive step: a packed cell's weight
                                    // compresses at most this (default)
            correction  interpolated; // or conservative (default
                                      // interpolated)
        }
    }
    \endverbatim

SourceFiles
    StressGradient.C

\*---------------------------------------------------------------------------*/

#ifndef StressGradient_H
#define StressGradient_H

#include "PackingModel.H"
#include "packingStepLimit.H"
#include "AveragingMethod.H"
#include "PtrList.H"
#include "tetIndices.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace PackingModels
{

template<class CloudType>
class StressGradient
:
    public PackingModel<CloudType>,
    public packingStepLimit
{
    // Private data

        //- The largest stress-wave Courant number c deltaT/h
        scalar maxStressCourant_;

        //- The smallest cell size of the mesh in its solved directions
        scalar cellSize_;

        //- The solids fraction up to which the adaptive step keeps the
        //  stress exact
        scalar alphaExact_;

        //- The compression by one packed cell's weight above the
        //  continuation point that the adaptive step allows
        scalar holdTolerance_;

        //- The step at which the continued stress holds that weight
        //  (VGREAT without gravity)
        scalar holdDeltaT_;

        //- The smaller of the exact and the hold step (the hold step
        //  before the first step with parcels)
        scalar maxDeltaT_;

        //- The slope of the continued stress, rho_p (Co h/deltaT)^2
        scalar slope_;

        //- The factors whose continuation points are alphaStar_ (exact
        //  factors, or the largest factor of each logarithmic bin)
        scalarList factors_;

        //- Whether factors_ are bins (more distinct factors than bins)
        bool binned_;

        //- The continuation point of each factor (bin)
        scalarList alphaStar_;

        //- The volume fraction average (the cloud's)
        const AveragingMethod<scalar>* volumeAverage_;

        //- Per factor: the stress tau(min(alpha, alpha*)), without f
        PtrList<AveragingMethod<scalar>> stressAverage_;

        //- Per factor: the excess max(alpha - alpha*, 0)
        PtrList<AveragingMethod<scalar>> excessAverage_;

        //- Whether the corrections are the transpose of the deposition
        bool conservative_;

        //- The mesh's tetrahedra (conservative: made on first use)
        List<tetIndices> tets_;

        //- Conservative: a nodal force per unit solids volume at the
        //  cell-centre nodes and at the point nodes
        struct nodalForce
        {
            vectorField cells;
            vectorField points;
        };

        //- Conservative, per factor: the nodal force of the f-free stress
        //  and of the excess (each parcel applies its own f and the slope)
        PtrList<nodalForce> stressForce_;
        PtrList<nodalForce> excessForce_;

        //- The step and factors of the last logged continuation
        scalar loggedDeltaT_;
        scalarList loggedFactors_;


    // Private Member Functions

        //- The distinct factors of the parcels on all processors, or the
        //  largest factor of each of nBins logarithmic bins
        void collectFactors();

        //- The index in factors_ for a parcel's factor
        label factorIndex(const scalar factor) const;

        //- Conservative: the force per unit solids volume of the nodes
        //  from the gradient of an averaged field
        autoPtr<nodalForce> nodalForces
        (
            const AveragingMethod<scalar>& field
        );

        //- Conservative: a nodal force at a parcel, with the weights of
        //  its deposit
        vector share
        (
            const nodalForce& force,
            const barycentric& w,
            const tetIndices& tetIs
        ) const;

        //- Log the continuation points when the step or factors change
        void logContinuation(const scalar deltaT);


public:

    //- Runtime type information
    TypeName("stressGradient");


    // Constructors

        //- Construct from the subModels dictionary and the cloud
        StressGradient(const dictionary& dict, CloudType& owner);

        //- Construct copy
        StressGradient(const StressGradient<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<PackingModel<CloudType>> clone() const
        {
            return autoPtr<PackingModel<CloudType>>
            (
                new StressGradient<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~StressGradient() = default;


    // Member Functions

        //- The most distinct factors kept exactly
        static const label nBins = 16;

        //- dtau/dalpha of the stress model at alpha (unit density, zero
        //  velocity variance), without the factor f
        scalar stressSlope(const scalar alpha) const;

        //- The solids fraction alpha* at which f dtau/dalpha reaches the
        //  slope: the stress is continued linearly above it
        scalar continuationPoint(const scalar factor, const scalar slope)
            const;

        //- The continued stress tau_f of a factor (parcels' density, zero
        //  velocity variance) at the given slope
        tmp<Field<scalar>> scaledStress
        (
            const Field<scalar>& alpha,
            const scalar factor,
            const scalar slope
        ) const;

        //- The slope above the continuation points at this step
        scalar slope() const
        {
            return slope_;
        }

        //- The smallest cell size in the solved directions
        scalar cellSize() const
        {
            return cellSize_;
        }

        //- The largest stress-wave Courant number
        scalar maxStressCourant() const
        {
            return maxStressCourant_;
        }

        //- The continuation point of a parcel's factor at this step
        scalar continuationPoint(const scalar factor) const
        {
            return alphaStar_[factorIndex(factor)];
        }

        //- The solids fraction up to which the adaptive step keeps the
        //  stress exact
        scalar alphaExact() const
        {
            return alphaExact_;
        }

        //- The largest step at which every parcel's stress is exact up to
        //  alphaExact and holds a packed cell within holdTolerance
        //  (packingStepLimit)
        virtual scalar maxDeltaT() const
        {
            return maxDeltaT_;
        }

        //- Compute (store true) or free (false) the stress fields
        virtual void cacheFields(const bool store);

        //- The velocity correction of a parcel
        virtual vector velocityCorrection
        (
            typename CloudType::parcelType& p,
            const scalar deltaT
        ) const;
};


} // End namespace PackingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "StressGradient.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
