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
    Foam::functionObjects::divergenceGuard

Group
    grpLagrangianFunctionObjects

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
    - the gas Courant number after the step's gas solve stays below
      maxCourant (checked before the next step's tracking, so that a gas
      that ran away stops the run with a message, not a floating-point
      trap);
    - no more than maxMassLoss of the solid mass vanishes: the cloud's mass
      is compared with what its injection models added, less what left
      through the patches its patch interaction declares an escape
      (EscapeAccounting of scaledMPPICFoam's cloud; OpenFOAM's own MPPIC
      cloud has no such sum, so there every loss counts), so an open system
      (an injection, an escape outlet) passes and a closed bed must keep
      its mass;
    - once the earliest injection has started (its SOI) and a step has
      passed, the cloud holds parcels (requireParcels: a bed with none is a
      broken positions file, not a bed);
    - no parcel holds more solid than its cell (phi_1 = n_p V_p/V_cell > 1,
      checked after the first step with parcels: the gas fraction would be
      bounded at once and the gas run away; such a run once hung in its
      tracking): check "fill", naming nParticle, d_p and the cell;
    - no parcel's tracking ran away (scaledMPPICFoam's cloud: TrackingLimit
      removed a parcel that crossed more than maxCellsPerStep cells in one
      step): check "tracking", naming the parcel, after the Courant check
      (a gas that ran away is the likelier cause).
    On a failure it writes the state at that time (for inspection), names the
    time, the check, the cell or the parcel count and the likely cause (the
    fill of the fullest parcel against its cell, parcelFill), writes the
    verdict and exits with FOAM FATAL ERROR.

    The cloud is scaledMPPICFoam's (basicScaledMPPICCloud: the solids
    fraction the gas saw, <cloud>:solidsFraction) or OpenFOAM's
    (basicKinematicMPPICCloud of MPPICFoam: its theta()).

    Output, in postProcessing/<name>/<startTime>/:
    - divergenceGuard.dat: at every write time and at a failure, the
      smoothed eps_s (now and the largest so far), the gas Courant number
      (now and the largest so far), the solid mass held, its share of the
      most held, and the mass escaped; the same figures are logged;
    - verdict: how the run ended, as a dictionary: outcome ok (the end time
      was reached), stopped (stopAt writeNow or noWriteNow) or failed, with
      the time, the check (finite, packing, Courant, mass, parcels), the
      message and the likely cause. A run that ended otherwise (killed,
      crashed) leaves none.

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
    In system/controlDict (every entry but type and libs optional; the
    defaults shown):
    \verbatim
    functions
    {
        divergenceGuard
        {
            type                divergenceGuard;
            libs                ("libscaledMPPICFunctionObjects.so");
            cloud               kinematicCloud;
            phi                 phi.air;    // default: phi.<continuousPhase>
            maxCourant          10;     // gas Courant number
            packingLimit        0.6;    // default: alphaPacked of the packing
                                        // model's particleStressModel, else 1
            packingTolerance    0.15;   // allowed excess of smoothed eps_s
                                        // (0.35 unless stressGradient)
            packingTime         0.05;   // s: how long it may last
            maxMassLoss         0.01;   // fraction of the solid mass
            requireParcels      true;   // no parcels after the first step
        }
    }
    \endverbatim
    Put it first in functions, so that it checks a step before the others
    act on it.

SourceFiles
    divergenceGuard.C
    divergenceGuardTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_divergenceGuard_H
#define functionObjects_divergenceGuard_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "volFields.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class divergenceGuard Declaration
\*---------------------------------------------------------------------------*/

class divergenceGuard
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private data

        //- The guard's dictionary
        dictionary dict_;

        //- The cloud and the gas flux
        word cloudName_;
        word phiName_;

        scalar maxCourant_;
        scalar packingLimit_;
        scalar packingTolerance_;
        scalar packingTime_;
        scalar maxMassLoss_;
        Switch requireParcels_;

        //- Whether the parcels have been checked for (requireParcels)
        bool parcelsChecked_;

        //- Whether the fill of the fullest parcel has been checked
        bool fillChecked_;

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
        //  face neighbours (on this and other processors)
        const scalarField stencilSize_;

        //- Whether the verdict has been written
        bool verdictWritten_;


    // Private Member Functions

        //- A positive entry of the dictionary (FatalIOError otherwise)
        scalar readPositive(const word& key, const scalar deflt) const;

        //- The number of cells in each cell's smoothing stencil
        tmp<scalarField> stencilSizes() const;

        //- eps_s averaged over each cell and its face neighbours
        tmp<scalarField> smoothed(const volScalarField& theta) const;

        //- The default packingTolerance for the cloud's packing model
        static scalar defaultPackingTolerance(const dictionary& subModels);

        //- Write the verdict (once)
        void writeVerdict
        (
            const word& outcome,
            const word& check,
            const string& message,
            const string& cause
        );

        //- Write the row of the figures and log the status line
        void writeStatus
        (
            const scalar alpha,
            const scalar Co,
            const scalar mass,
            const scalar escaped
        );

        //- Write the state, the verdict, then stop with the message
        void fail
        (
            const word& check,
            const string& what,
            const string& cause
        );

        //- Read the cloud-dependent defaults, and check the entries
        template<class CloudType>
        void readFor(const CloudType& cloud);

        //- Check the state after a step with the cloud and the solids
        //  fraction the gas saw
        template<class CloudType>
        void check
        (
            const CloudType& cloud,
            const volScalarField& theta,
            const scalar escaped,
            const label runaways = 0,
            const string& runaway = string::null
        );

        //- The earliest start of injection (SOI) of the cloud's injection
        //  models, or -GREAT without any
        template<class CloudType>
        static scalar earliestInjection(const CloudType& cloud);

        //- The mass the injection models added in all, on all processors
        template<class CloudType>
        static scalar massInjected(const CloudType& cloud);


public:

    //- Runtime type information
    TypeName("divergenceGuard");


    // Constructors

        //- Construct from Time and dictionary
        divergenceGuard
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        //- No copy construct
        divergenceGuard(const divergenceGuard&) = delete;

        //- No copy assignment
        void operator=(const divergenceGuard&) = delete;


    //- Destructor
    virtual ~divergenceGuard() = default;


    // Member Functions

        //- Read the entries
        virtual bool read(const dictionary& dict);

        //- Check the step; fails (exits) on divergence
        virtual bool execute();

        //- Nothing: the figures are written by execute at write times
        virtual bool write();

        //- The end time was reached: the verdict is ok
        virtual bool end();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "divergenceGuardTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
