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

#include "solvedCellSize.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::scalar Foam::solvedCellSize(const polyMesh& mesh, const label celli)
{
    const boundBox bb(mesh.points(), mesh.cellPoints()[celli], false);
    const Vector<label>& solved = mesh.solutionD();
    scalar size = GREAT;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solved[d] > 0)
        {
            size = min(size, bb.span()[d]);
        }
    }
    return size;
}


Foam::scalar Foam::smallestSolvedCellSize(const polyMesh& mesh)
{
    scalar size = GREAT;
    for (label celli = 0; celli < mesh.nCells(); ++celli)
    {
        size = min(size, solvedCellSize(mesh, celli));
    }
    return returnReduce(size, minOp<scalar>());
}


Foam::scalar Foam::largestSolvedCellSize(const polyMesh& mesh)
{
    scalar size = 0;
    for (label celli = 0; celli < mesh.nCells(); ++celli)
    {
        size = max(size, solvedCellSize(mesh, celli));
    }
    return returnReduce(size, maxOp<scalar>());
}


// ************************************************************************* //
