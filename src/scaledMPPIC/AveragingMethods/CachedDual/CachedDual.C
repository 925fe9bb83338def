/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | scaledMPPICFoam: scaled MP-PIC for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2013-2017 OpenFOAM Foundation
-------------------------------------------------------------------------------
License
    This file is part of scaledMPPICFoam, built on OpenFOAM.

    scaledMPPICFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version. See the file LICENSE.

    It follows OpenFOAM's Dual averaging
    (src/lagrangian/intermediate/submodels/MPPIC/AveragingMethods/Dual),
    whose notice is kept above.

\*---------------------------------------------------------------------------*/

#include "CachedDual.H"
#include "particleTetCache.H"
#include "coupledPointPatchField.H"

// * * * * * * * * * * * * * * * Local Data  * * * * * * * * * * * * * * * //

namespace
{
    // Whether the log has said that this averaging is in use: once a run,
    // so that a user (and a test) can see what the case selected
    bool cachedDualAnnounced = false;
}

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

template<class Type>
Foam::labelList
Foam::AveragingMethods::CachedDual<Type>::sizing(const fvMesh& mesh)
{
    return labelList({mesh.nCells(), mesh.nPoints()});
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Type>
Foam::AveragingMethods::CachedDual<Type>::CachedDual
(
    const IOobject& io,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    AveragingMethod<Type>(io, dict, mesh, sizing(mesh)),
    volumeCell_(mesh.V()),
    volumeDual_(dualMeshVolumes::New(mesh).volumeDual()),
    dataCell_(FieldField<Field, Type>::operator[](0)),
    dataDual_(FieldField<Field, Type>::operator[](1))
{
    if (!cachedDualAnnounced)
    {
        cachedDualAnnounced = true;
        Info<< "Averaging method dualCached: OpenFOAM's dual averaging with"
            << " the dual-mesh volumes computed once" << endl;
    }
}


template<class Type>
Foam::AveragingMethods::CachedDual<Type>::CachedDual
(
    const CachedDual<Type>& am
)
:
    AveragingMethod<Type>(am),
    volumeCell_(am.volumeCell_),
    volumeDual_(am.volumeDual_),
    dataCell_(FieldField<Field, Type>::operator[](0)),
    dataDual_(FieldField<Field, Type>::operator[](1))
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
void Foam::AveragingMethods::CachedDual<Type>::syncDualData()
{
    this->mesh_.globalData().syncPointData
    (
        dataDual_,
        plusEqOp<Type>(),
        mapDistribute::transform()
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::AveragingMethods::CachedDual<Type>::add
(
    const barycentric& coordinates,
    const tetIndices& tetIs,
    const Type& value
)
{
    const triFace triIs(particleTetCache::faceTriIs(this->mesh_, tetIs));

    dataCell_[tetIs.cell()] +=
        coordinates[0]*value/(0.25*volumeCell_[tetIs.cell()]);

    for (label i = 0; i < 3; ++i)
    {
        dataDual_[triIs[i]] +=
            coordinates[i+1]*value/(0.25*volumeDual_[triIs[i]]);
    }
}


template<class Type>
Type Foam::AveragingMethods::CachedDual<Type>::interpolate
(
    const barycentric& coordinates,
    const tetIndices& tetIs
) const
{
    const triFace triIs(particleTetCache::faceTriIs(this->mesh_, tetIs));

    return
        coordinates[0]*dataCell_[tetIs.cell()]
      + coordinates[1]*dataDual_[triIs[0]]
      + coordinates[2]*dataDual_[triIs[1]]
      + coordinates[3]*dataDual_[triIs[2]];
}


template<class Type>
typename Foam::AveragingMethods::CachedDual<Type>::TypeGrad
Foam::AveragingMethods::CachedDual<Type>::interpolateGrad
(
    const barycentric& coordinates,
    const tetIndices& tetIs
) const
{
    const triFace triIs(particleTetCache::faceTriIs(this->mesh_, tetIs));
    const label celli(tetIs.cell());
    const pointField& points = this->mesh_.points();
    const vector& c = this->mesh_.C()[celli];

    // The linear interpolant on the tetrahedron (cell centre, face triangle)
    const tensor T
    (
        inv(tensor(points[triIs[0]] - c, points[triIs[1]] - c, points[triIs[2]] - c))
    );
    const vector t(- T.T().x() - T.T().y() - T.T().z());

    const TypeGrad S
    (
        dataDual_[triIs[0]],
        dataDual_[triIs[1]],
        dataDual_[triIs[2]]
    );

    return (T & S) + (t*dataCell_[celli]);
}


template<class Type>
void Foam::AveragingMethods::CachedDual<Type>::average()
{
    syncDualData();
    AveragingMethod<Type>::average();
}


template<class Type>
void Foam::AveragingMethods::CachedDual<Type>::average
(
    const AveragingMethod<scalar>& weight
)
{
    syncDualData();
    AveragingMethod<Type>::average(weight);
}


template<class Type>
Foam::tmp<Foam::Field<Type>>
Foam::AveragingMethods::CachedDual<Type>::primitiveField() const
{
    return tmp<Field<Type>>(dataCell_);
}


// ************************************************************************* //
