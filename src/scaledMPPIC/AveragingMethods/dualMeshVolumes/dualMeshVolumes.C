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

#include "dualMeshVolumes.H"
#include "polyMeshTetDecomposition.H"
#include "volFields.H"
#include "globalMeshData.H"

namespace Foam
{
    defineTypeNameAndDebug(dualMeshVolumes, 0);
}


void Foam::dualMeshVolumes::calculate()
{
    const fvMesh& mesh = mesh_;

    volumeDual_.setSize(mesh.nPoints());
    volumeDual_ = Zero;

    forAll(mesh.C(), celli)
    {
        for
        (
            const tetIndices& tetIs
          : polyMeshTetDecomposition::cellTetIndices(mesh, celli)
        )
        {
            const triFace triIs = tetIs.faceTriIs(mesh);
            const scalar v = tetIs.tet(mesh).mag();
            volumeDual_[triIs[0]] += v;
            volumeDual_[triIs[1]] += v;
            volumeDual_[triIs[2]] += v;
        }
    }

    mesh.globalData().syncPointData
    (
        volumeDual_,
        plusEqOp<scalar>(),
        mapDistribute::transform()
    );
}


Foam::dualMeshVolumes::dualMeshVolumes(const fvMesh& mesh)
:
    MeshObject<fvMesh, MoveableMeshObject, dualMeshVolumes>(mesh),
    volumeDual_()
{
    calculate();
}


bool Foam::dualMeshVolumes::movePoints()
{
    calculate();
    return true;
}


// ************************************************************************* //
