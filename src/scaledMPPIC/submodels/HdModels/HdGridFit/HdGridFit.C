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

#include "HdGridFit.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

bool Foam::HdGridFit::homogeneous(const HdModel& Hd)
{
    const scalar Res[] = {0, 1, 10, 100, 1000};
    for (label i = 0; i <= 70; ++i)
    {
        const scalar alphac = min(0.3 + 0.01*i, 1.0);
        for (const scalar Re : Res)
        {
            if (mag(Hd.Hd(alphac, Re) - 1) > 1e-9)
            {
                return false;
            }
        }
    }
    return true;
}


Foam::HdGridFit::verdict Foam::HdGridFit::judge
(
    const bool homogeneous,
    const scalar cellOverDp
)
{
    if (cellOverDp > studiedCoarsest)
    {
        return verdict::unmeasured;
    }
    return homogeneous ? verdict::fits : verdict::misfit;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::HdGridFit::HdGridFit
(
    const HdModel& Hd,
    const scalar cellSize,
    const scalar dMin,
    const scalar dMax
)
:
    homogeneous_(homogeneous(Hd)),
    cellSize_(cellSize),
    dMin_(dMin),
    dMax_(dMax)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::HdGridFit::report() const
{
    OStringStream os;
    os.precision(4);
    os  << "EMMSBubbling drag on this grid: cells up to " << cellSize_
        << " m = " << cellOverDp() << " d_p (d_p " << dMin_;
    if (dMax_ > dMin_)
    {
        os  << " .. " << dMax_;
    }
    os  << " m), "
        << (homogeneous_ ? "H_d = 1 (Ergun/Wen-Yu)" : "a sub-grid H_d (not 1)")
        << nl << "    ";

    switch (result())
    {
        case verdict::fits:
            os  << "fits the grid: the grid study (cells of " << studiedFinest
                << "-" << studiedCoarsest << " d_p) found H_d = 1 closer to"
                << " the paper's grid than the two-phase H_d on every grid";
            break;
        case verdict::misfit:
            os  << "WARNING: does not fit the grid: the grid study (cells of "
                << studiedFinest << "-" << studiedCoarsest << " d_p) found"
                << " the two-phase H_d farther from the paper's grid than"
                << " H_d = 1 on every grid; cells this fine resolve the"
                << " bubbles a sub-grid H_d corrects for. Use HdModel { type"
                << " constant; value 1; }";
            break;
        case verdict::unmeasured:
            os  << "cells coarser than the grid study's (up to "
                << studiedCoarsest << " d_p): whether this grid needs a"
                << " sub-grid H_d is not measured";
            break;
    }
    return os.str();
}


// ************************************************************************* //
