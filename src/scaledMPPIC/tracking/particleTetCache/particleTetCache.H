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
    Foam::particleTetCache

Description
    The tetrahedron transforms of a static mesh, computed once, for the
    parcel tracking: for each tet of the decomposition (cell, face, tet
    point), the forward transform A of particle::position() and the reverse
    transform (detA, T) of particle::trackToStationaryTri, with the
    floating-point operations of OpenFOAM's particle class in its order, so
    that positions and tracks are the same to the last bit.

    OpenFOAM rebuilds both from the mesh at every call (the face, its base
    point, the owner test, the points); a parcel step calls them several
    times. Our build of OpenFOAM's particle header (the patch in
    tracking/particlePatch, applied by Allwmake) looks them up here while
    a cache serves the particle's mesh; any other mesh, and a moving mesh,
    take OpenFOAM's own path. Memory: 25 scalars and 3 labels per tet (12
    tets per hexahedron: 2.5 kB a cell). Our dual averaging takes the tets'
    face triangles from it too.

Usage
    Selected in constant/cloudProperties (the cloud builds the cache):
    \verbatim
    solution
    {
        trackingGeometry    cached;     // cached (default) | recomputed
    }
    \endverbatim

SourceFiles
    particleTetCache.C

\*---------------------------------------------------------------------------*/

#ifndef particleTetCache_H
#define particleTetCache_H

#include "polyMesh.H"
#include "barycentricTensor.H"
#include "tetIndices.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class particleTetCache Declaration
\*---------------------------------------------------------------------------*/

class particleTetCache
{
    // Private Data

        const polyMesh& mesh_;

        //- The mesh's face owners (held: polyMesh::faceOwner() is a call)
        const labelList& owner_;

        //- First tet of each face seen from its owner, and from its
        //  neighbour (-1 on boundary faces)
        labelList ownerStart_;
        labelList neighbourStart_;

        //- Forward transform of each tet (particle::stationaryTetTransform)
        List<barycentricTensor> A_;

        //- Reverse transform of each tet
        //  (particle::stationaryTetReverseTransform)
        List<barycentricTensor> T_;
        scalarList detA_;

        //- Mesh points of each tet's face triangle (tetIndices::faceTriIs)
        List<triFace> triIs_;


public:

    //- Runtime type information
    ClassName("particleTetCache");


    // Constructors

        //- Compute the transforms of every tet of a mesh
        explicit particleTetCache(const polyMesh& mesh);

        //- No copy construct
        particleTetCache(const particleTetCache&) = delete;

        //- No copy assignment
        void operator=(const particleTetCache&) = delete;


    //- Destructor: particles no longer use it
    ~particleTetCache();


    // Member Functions

        //- Let the particles of its mesh use this cache
        void activate() const;

        //- The cache the particles use, or nullptr
        static const particleTetCache* active();

        //- The face triangle of a tet: from the active cache where it
        //  serves the mesh, else from the mesh (tetIndices::faceTriIs)
        static inline triFace faceTriIs
        (
            const polyMesh& mesh,
            const tetIndices& tetIs
        )
        {
            const particleTetCache* c = active();
            if (c && c->serves(mesh))
            {
                return c->triIs_
                [
                    c->index(tetIs.cell(), tetIs.face(), tetIs.tetPt())
                ];
            }
            return tetIs.faceTriIs(mesh);
        }

        //- Whether this cache holds the tets of a particle on mesh
        inline bool serves(const polyMesh& mesh) const
        {
            return &mesh == &mesh_ && !mesh.moving();
        }

        //- The cache index of a tet (tetPti from 1 to the face size - 2)
        inline label index
        (
            const label celli,
            const label facei,
            const label tetPti
        ) const
        {
            return
                (owner_[facei] == celli
                  ? ownerStart_[facei]
                  : neighbourStart_[facei])
              + tetPti - 1;
        }

        inline const barycentricTensor& A(const label tetI) const
        {
            return A_[tetI];
        }

        inline const barycentricTensor& T(const label tetI) const
        {
            return T_[tetI];
        }

        inline scalar detA(const label tetI) const
        {
            return detA_[tetI];
        }

        //- Number of tets held
        label size() const
        {
            return A_.size();
        }

        //- Bytes held
        label bytes() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
