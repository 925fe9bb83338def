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
    Foam::HdGridFit

Description
    Whether the heterogeneity index of the EMMS/bubbling drag (paper
    Eq. 30) fits the grid it runs on, by the rule of our grid study
    (validation/gridStudy, validation/report/grid/report.md): bed 1 of the
    paper with the scaled method on cells of 10.5 to 105 d_p, each grid
    with H_d = 1 and with the two-phase H_d, measured against the paper's
    grid. H_d = 1 (plain Ergun/Wen-Yu) was closer than the two-phase H_d
    on every grid, beyond the noise: cells of up to 105 d_p resolve the
    bubbles well enough that a sub-grid correction spoils the answer.

        H_d = 1 everywhere       cells <= 105 d_p: fits
        a sub-grid H_d (!= 1)    cells <= 105 d_p: does not fit
        either                   cells  > 105 d_p: not measured

    The cell size is the coarsest cell's extent in the solved directions
    (solvedCellSize), d_p the parcels' sample diameter (never k d_p). The
    drag writes the verdict once, on the first step with parcels.

Usage
    \verbatim
    const HdGridFit fit(Hd, largestSolvedCellSize(mesh), dMin, dMax);
    Info<< fit.report() << endl;
    \endverbatim

SourceFiles
    HdGridFit.C

\*---------------------------------------------------------------------------*/

#ifndef HdGridFit_H
#define HdGridFit_H

#include "HdModel.H"
#include "string.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class HdGridFit
{
public:

    //- The cells of the grid study, in d_p: the paper's 2 mm grid and the
    //  coarsest, 20 mm (bed 1, d_p 0.19 mm)
    static constexpr scalar studiedFinest = 10.5;
    static constexpr scalar studiedCoarsest = 105;

    //- What the rule says of a drag on a grid
    enum class verdict { fits, misfit, unmeasured };

    //- Whether H_d is 1 over the voidages and Reynolds numbers of a bed
    //  (eps_g 0.3-1, Re 0-1000)
    static bool homogeneous(const HdModel& Hd);

    //- The rule: from whether H_d is 1 and the cell size in d_p
    static verdict judge(const bool homogeneous, const scalar cellOverDp);


private:

    // Private data

        const bool homogeneous_;
        const scalar cellSize_;
        const scalar dMin_;
        const scalar dMax_;


public:

    // Constructors

        //- From the H_d model, the coarsest cell size and the range of d_p
        HdGridFit
        (
            const HdModel& Hd,
            const scalar cellSize,
            const scalar dMin,
            const scalar dMax
        );


    // Member Functions

        //- The coarsest cell in the smallest d_p (the sub-grid scale at
        //  its largest)
        scalar cellOverDp() const
        {
            return cellSize_/dMin_;
        }

        verdict result() const
        {
            return judge(homogeneous_, cellOverDp());
        }

        //- The lines of the start-up report
        string report() const;
};


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
