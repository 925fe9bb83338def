/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | scaledMPPICFoam: scaled MP-PIC for OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2011-2017 OpenFOAM Foundation
    Copyright (C) 2017-2019 OpenCFD Ltd.
-------------------------------------------------------------------------------
License
    This file is part of scaledMPPICFoam, built on OpenFOAM.

    scaledMPPICFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version. See the file LICENSE.

    The transforms follow particle::stationaryTetTransform and
    particle::stationaryTetReverseTransform of OpenFOAM's particle class
    (src/lagrangian/basic/particle), whose notice is kept above.

\*---------------------------------------------------------------------------*/

#include "particleTetCache.H"
#include "particle.H"
#include "tetIndices.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(particleTetCache, 0);
}

// Declared by our build of particle.H
const Foam::particleTetCache* Foam::particle::tetCache_ = nullptr;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleTetCache::particleTetCache(const polyMesh& mesh)
:
    mesh_(mesh),
    owner_(mesh.faceOwner()),
    ownerStart_(mesh.nFaces(), -1),
    neighbourStart_(mesh.nFaces(), -1)
{
    const faceList& faces = mesh.faces();
    const labelList& neighbour = mesh.faceNeighbour();

    label n = 0;
    forAll(faces, facei)
    {
        const label nTets = faces[facei].size() - 2;
        ownerStart_[facei] = n;
        n += nTets;
        if (mesh.isInternalFace(facei))
        {
            neighbourStart_[facei] = n;
            n += nTets;
        }
    }

    A_.setSize(n);
    T_.setSize(n);
    detA_.setSize(n);
    triIs_.setSize(n);

    const vectorField& ccs = mesh.cellCentres();
    const pointField& pts = mesh.points();

    forAll(faces, facei)
    {
        for (label side = 0; side < 2; ++side)
        {
            const label start =
                side == 0 ? ownerStart_[facei] : neighbourStart_[facei];
            if (start < 0)
            {
                continue;
            }
            const label celli = side == 0 ? owner_[facei] : neighbour[facei];

            for (label tetPti = 1; tetPti < faces[facei].size() - 1; ++tetPti)
            {
                const label tetI = start + tetPti - 1;

                // stationaryTetGeometry and stationaryTetTransform
                const triFace triIs
                (
                    tetIndices(celli, facei, tetPti).faceTriIs(mesh)
                );
                triIs_[tetI] = triIs;
                const barycentricTensor A
                (
                    ccs[celli],
                    pts[triIs[0]],
                    pts[triIs[1]],
                    pts[triIs[2]]
                );
                A_[tetI] = A;

                // stationaryTetReverseTransform
                const vector ab = A.b() - A.a();
                const vector ac = A.c() - A.a();
                const vector ad = A.d() - A.a();
                const vector bc = A.c() - A.b();
                const vector bd = A.d() - A.b();

                detA_[tetI] = ab & (ac ^ ad);

                T_[tetI] = barycentricTensor
                (
                    bd ^ bc,
                    ac ^ ad,
                    ad ^ ab,
                    ab ^ ac
                );
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::particleTetCache::~particleTetCache()
{
    if (particle::tetCache_ == this)
    {
        particle::tetCache_ = nullptr;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleTetCache::activate() const
{
    particle::tetCache_ = this;
}


const Foam::particleTetCache* Foam::particleTetCache::active()
{
    return particle::tetCache_;
}


Foam::label Foam::particleTetCache::bytes() const
{
    return
        label(A_.size() + T_.size())*label(sizeof(barycentricTensor))
      + label(detA_.size())*label(sizeof(scalar))
      + label(triIs_.size())*label(sizeof(triFace))
      + label(ownerStart_.size() + neighbourStart_.size())*label(sizeof(label));
}


// ************************************************************************* //
