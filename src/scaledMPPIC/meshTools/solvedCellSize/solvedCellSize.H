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
    The size of a cell in the directions a mesh solves: the smallest extent
    of the cell's bounding box over those directions, so that the one-cell
    depth of a pseudo-2D mesh does not count. Used for the limits that
    compare a length per step with a cell (stress waves, parcel sizes).

Usage
    \verbatim
    const scalar h = smallestSolvedCellSize(mesh);      // all processors
    const scalar H = largestSolvedCellSize(mesh);       // all processors
    const scalar hi = solvedCellSize(mesh, celli);
    \endverbatim

SourceFiles
    solvedCellSize.C

\*---------------------------------------------------------------------------*/

#ifndef solvedCellSize_H
#define solvedCellSize_H

#include "polyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The smallest bounding-box extent of a cell in the solved directions
scalar solvedCellSize(const polyMesh& mesh, const label celli);

//- The smallest solvedCellSize of the mesh, over all processors
scalar smallestSolvedCellSize(const polyMesh& mesh);

//- The largest solvedCellSize of the mesh, over all processors
scalar largestSolvedCellSize(const polyMesh& mesh);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
