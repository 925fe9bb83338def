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

Description
    The Courant number of a face volume flux phi over the step deltaT,

        Co = 0.5 deltaT sum_faces |phi| / V_cell,

    largest and mean over the cells of all processors, as OpenFOAM's
    CourantNo.H. The solver's time-step control and the function objects
    (divergenceGuard, bedMonitor) take it from here, so that they report
    the same figure: the Courant number of the gas flux phic, not of the
    interstitial velocity. Also the name of the gas phase, whence the names
    of its fields.

Usage
    \verbatim
    scalar meanCo = 0;
    const scalar maxCo = gasCourantNumber(phic, meanCo);
    \endverbatim

SourceFiles
    gasCourantNumber.C

\*---------------------------------------------------------------------------*/

#ifndef gasCourantNumber_H
#define gasCourantNumber_H

#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The largest Courant number of phi over the current deltaT, and the mean
scalar gasCourantNumber(const surfaceScalarField& phi, scalar& meanCo);

//- The largest Courant number of phi over the current deltaT
scalar gasCourantNumber(const surfaceScalarField& phi);

//- The gas phase's name of the solver's transportProperties
//  (continuousPhase of OpenFOAM's MPPIC solvers), or empty: the suffix of
//  the gas fields (alpha.air, phi.air) the function objects look up
word continuousPhase(const objectRegistry& obr);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
