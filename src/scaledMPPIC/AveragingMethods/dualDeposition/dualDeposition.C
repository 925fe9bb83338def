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

#include "dualDeposition.H"
#include "dualMeshVolumes.H"
#include "polyMeshTetDecomposition.H"
#include "globalMeshData.H"

namespace Foam
{
    defineTypeNameAndDebug(dualDeposition, 0);
}


void Foam::dualDeposition::calculate()
{
    const fvMesh& mesh = mesh_;
    const scalarField& volumeDual = dualMeshVolumes::New(mesh).volumeDual();

    cellPoints_.setSize(mesh.nCells());
    shares_.setSize(mesh.nCells());

    DynamicList<label> pts;
    DynamicList<scalar> vols;
    forAll(cellPoints_, celli)
    {
        pts.clear();
        vols.clear();
        for
        (
            const tetIndices& tetIs
          : polyMeshTetDecomposition::cellTetIndices(mesh, celli)
        )
        {
            const triFace triIs = tetIs.faceTriIs(mesh);
            const scalar v = tetIs.tet(mesh).mag();
            for (const label pointi : triIs)
            {
                const label k = pts.find(pointi);
                if (k < 0)
                {
                    pts.append(pointi);
                    vols.append(v);
                }
                else
                {
                    vols[k] += v;
                }
            }
        }
        cellPoints_[celli] = pts;
        shares_[celli].setSize(pts.size());
        forAll(pts, k)
        {
            shares_[celli][k] = vols[k]/volumeDual[pts[k]];
        }
    }

    // The even shares: each cell's volume split equally among its points,
    // so that no diagonal of a face triangulation weighs its two points
    // more (the tetrahedra's volumes do: see the header)
    scalarField evenDual(mesh.nPoints(), Zero);
    forAll(cellPoints_, celli)
    {
        const scalar w = mesh.V()[celli]/cellPoints_[celli].size();
        for (const label pointi : cellPoints_[celli])
        {
            evenDual[pointi] += w;
        }
    }
    mesh.globalData().syncPointData
    (
        evenDual,
        plusEqOp<scalar>(),
        mapDistribute::transform()
    );
    evenShares_.setSize(mesh.nCells());
    forAll(cellPoints_, celli)
    {
        const labelList& cp = cellPoints_[celli];
        const scalar w = mesh.V()[celli]/cp.size();
        evenShares_[celli].setSize(cp.size());
        forAll(cp, k)
        {
            evenShares_[celli][k] = w/evenDual[cp[k]];
        }
    }
}


Foam::dualDeposition::dualDeposition(const fvMesh& mesh)
:
    MeshObject<fvMesh, MoveableMeshObject, dualDeposition>(mesh)
{
    calculate();
}


Foam::tmp<Foam::scalarField> Foam::dualDeposition::fraction
(
    const scalarField& cellVolume,
    scalarField& pointVolume,
    const bool even
) const
{
    const List<scalarList>& shares = even ? evenShares_ : shares_;
    mesh_.globalData().syncPointData
    (
        pointVolume,
        plusEqOp<scalar>(),
        mapDistribute::transform()
    );

    tmp<scalarField> tfrac(new scalarField(cellVolume));
    scalarField& frac = tfrac.ref();
    forAll(frac, celli)
    {
        const labelList& pts = cellPoints_[celli];
        const scalarList& s = shares[celli];
        forAll(pts, k)
        {
            frac[celli] += s[k]*pointVolume[pts[k]];
        }
    }
    frac /= mesh_.V();
    return tfrac;
}


bool Foam::dualDeposition::movePoints()
{
    calculate();
    return true;
}


// ************************************************************************* //
