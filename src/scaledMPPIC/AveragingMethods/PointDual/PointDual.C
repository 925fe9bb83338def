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

#include "PointDual.H"

// * * * * * * * * * * * * * * * Local Data  * * * * * * * * * * * * * * * //

namespace
{
    // Whether the log has said that this averaging is in use (once a run)
    bool pointDualAnnounced = false;
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Type>
Foam::AveragingMethods::PointDual<Type>::PointDual
(
    const IOobject& io,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    CachedDual<Type>(io, dict, mesh, false),
    deposition_(dualDeposition::New(mesh))
{
    if (!pointDualAnnounced)
    {
        pointDualAnnounced = true;
        Info<< "Averaging method dualPoints: the dual averaging with each"
            << " parcel's cell-centre share passed on to the cell's points"
            << " (the wider kernel)" << endl;
    }
}


template<class Type>
Foam::AveragingMethods::PointDual<Type>::PointDual
(
    const PointDual<Type>& am
)
:
    CachedDual<Type>(am),
    deposition_(am.deposition_)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
void Foam::AveragingMethods::PointDual<Type>::cellsFromPoints()
{
    const labelListList& cellPoints = deposition_.cellPoints();
    const List<scalarList>& weights = deposition_.cellWeights();

    forAll(this->dataCell_, celli)
    {
        const labelList& pts = cellPoints[celli];
        const scalarList& w = weights[celli];
        Type value = pTraits<Type>::zero;
        forAll(pts, k)
        {
            value += w[k]*this->dataDual_[pts[k]];
        }
        this->dataCell_[celli] = value;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::AveragingMethods::PointDual<Type>::add
(
    const barycentric& coordinates,
    const tetIndices& tetIs,
    const Type& value
)
{
    const triFace triIs(tetIs.faceTriIs(this->mesh_));
    const scalarField& volumeDual = this->volumeDual_;

    // A point's kernel holds a third of its dual volume (the rest of the
    // tetrahedra's volume is the cell centres' share, passed on here too)
    for (label i = 0; i < 3; ++i)
    {
        this->dataDual_[triIs[i]] +=
            coordinates[i+1]*value/(volumeDual[triIs[i]]/3);
    }

    const label celli = tetIs.cell();
    const labelList& pts = deposition_.cellPoints()[celli];
    const scalarList& w = deposition_.cellWeights()[celli];
    forAll(pts, k)
    {
        this->dataDual_[pts[k]] +=
            coordinates[0]*w[k]*value/(volumeDual[pts[k]]/3);
    }
}


template<class Type>
void Foam::AveragingMethods::PointDual<Type>::average()
{
    this->syncDualData();
    AveragingMethod<Type>::average();
    cellsFromPoints();
}


template<class Type>
void Foam::AveragingMethods::PointDual<Type>::average
(
    const AveragingMethod<scalar>& weight
)
{
    this->syncDualData();
    AveragingMethod<Type>::average(weight);
    cellsFromPoints();
}


// ************************************************************************* //
