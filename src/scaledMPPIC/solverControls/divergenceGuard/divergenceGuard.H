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
    Foam::divergenceGuard

Description
    Stops a diverging MP-PIC run with a message instead of letting it run on
    (or crash later without one). Checked after every time step:
    - the gas velocity and pressure, the parcels' velocities and the solids
      fraction are finite;
    - the solids volume fraction, smoothed over each cell and its face
      neighbours (one parcel can fill a large part of a cell, so the raw cell
      value is noisy), stays below packingLimit + packingTolerance, or does
      so again within packingTime (simulated seconds: a bed packed too tight
      at the start, or hit by a slug, relaxes within a few hundredths of a
      second; parcels too large for their cells never do);
    - the gas Courant number stays below maxCourant (the solver passes the
      larger of the step's start and the flux after its gas solve, so that
      a gas that ran away stops the run before the next tracking);
    - no more than maxMassLoss of the solid mass vanishes: the cloud's mass
      is compared with what its injection models added, less what left
      through the patches its patch interaction declares an escape
      (EscapeAccounting), so an open system (an injection, an escape
      outlet) passes and a closed bed must keep its mass;
    - once the earliest injection has started (its SOI) and a step has
      passed, the cloud holds parcels (requireParcels: a bed with none is a
      broken positions file, not a bed).
    On a failure it writes the state at that time (for inspection), names the
    time, the check, the cell or the parcel count and the likely cause (the
    fill phi_1 = n_p V_p/V_cell of the fullest parcel and its size k d_p,
    k = n_p^(1/3), against the cell), and exits with FOAM FATAL ERROR.

    A line "divergenceGuard: ..." with the current and largest values (and
    the mass escaped through escape patches) is logged at every write time
    and before a failure.

    The default tolerance depends on the packing model, measured on
    healthy runs: with stressGradient (its stress continued where the
    stress waves reach maxStressCourant) the largest smoothed eps_s was
    0.62 in 5 s of bubbling bed 1 quick (n_p 1000), 0.70-0.73 in the first
    0.1 s of a bed whose parcels fill half a cell (phi_1 0.5), so 0.15;
    OpenFOAM's explicit and implicit models let dense spots pass
    alphaPacked (0.69-0.75 in the first 0.3 s of bed 1 quick, n_p 2000,
    and 0.89 for moments within 2 s), so 0.35 for them. Basic (cell)
    averaging let the same bed pile up to 1.0-1.2 within 0.05 s.

Usage
    In system/controlDict (every entry optional; the defaults shown):
    \verbatim
    divergenceGuard
    {
        active              true;
        maxCourant          10;     // gas Courant number
        packingLimit        0.6;    // default: alphaPacked of the packing
                                    // model's particleStressModel, else 1
        packingTolerance    0.15;   // allowed excess of smoothed eps_s
                                    // (0.35 unless stressGradient)
        packingTime         0.05;   // s: how long it may last
        maxMassLoss         0.01;   // fraction of the solid mass
        requireParcels      true;   // no parcels after the first step
    }
    \endverbatim

SourceFiles
    divergenceGuard.C
    divergenceGuardTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef divergenceGuard_H
#define divergenceGuard_H

#include "fvMesh.H"
#include "volFields.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class divergenceGuard
{
    // Private data

        const fvMesh& mesh_;

        //- The guard's dictionary (controlDict/divergenceGuard)
        const dictionary dict_;

        Switch active_;
        scalar maxCourant_;
        scalar packingLimit_;
        scalar packingTolerance_;
        scalar packingTime_;
        scalar maxMassLoss_;
        Switch requireParcels_;

        //- Whether a step has been checked
        bool checked_;

        //- Since when the smoothed eps_s has been over the limit (or -1)
        scalar overPackedSince_;

        //- The largest solid mass the cloud has held or was expected to
        scalar massMax_;

        //- The solid mass not accounted for by the injection and escape
        //  totals at the first check (the mass a restart starts with)
        scalar massBase_;

        //- Whether massBase_ is set
        bool massBaseSet_;

        //- The largest smoothed eps_s and Courant number so far
        scalar alphaMaxSeen_;
        scalar CoMaxSeen_;

        //- The cells each cell's smoothed eps_s averages: itself and its
        //  face neighbours (on this and other processors); mesh only
        const scalarField stencilSize_;


    // Private Member Functions

        //- A positive entry of the dictionary (FatalIOError otherwise)
        scalar readPositive(const word& key, const scalar deflt) const;

        //- The number of cells in each cell's smoothing stencil
        tmp<scalarField> stencilSizes() const;

        //- eps_s averaged over each cell and its face neighbours
        tmp<scalarField> smoothed(const volScalarField& theta) const;

        //- The default packingTolerance for the cloud's packing model
        static scalar defaultPackingTolerance(const dictionary& subModels);

        //- The size of a cell in the solved directions (smallest extent)
        scalar cellSize(const label celli) const;

        //- Write the state, then stop with the message
        void fail(const string& what, const string& cause) const;

        //- The earliest start of injection (SOI) of the cloud's injection
        //  models, or -GREAT without any
        template<class CloudType>
        static scalar earliestInjection(const CloudType& cloud);

        //- The mass the injection models added in all, on all processors
        template<class CloudType>
        static scalar massInjected(const CloudType& cloud);

        //- The parcel that fills the largest part of its cell: a line
        //  that says phi_1 and k d_p against the cell size
        template<class CloudType>
        string parcelFill(const CloudType& cloud) const;


public:

    // Constructors

        //- Construct from the mesh and the cloud (whose packing model gives
        //  the default packing limit, Foam::packingLimit)
        template<class CloudType>
        divergenceGuard(const fvMesh& mesh, const CloudType& cloud);


    // Member Functions

        //- Check the state after a time step; fails (exits) on divergence
        template<class CloudType>
        void check
        (
            const CloudType& cloud,
            const volScalarField& theta,
            const volVectorField& U,
            const volScalarField& p,
            const scalar CoNum
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "divergenceGuardTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
