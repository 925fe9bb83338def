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
    Foam::dualMeshVolumes

Description
    The volumes of the dual mesh that the dual averaging of MP-PIC uses: for
    each mesh point, the sum of the volumes of the cell tetrahedra that have
    it as a face-triangle vertex, synchronised across processors. They depend
    on the mesh only, so they are computed once and kept on the mesh (and
    recomputed if its points move), instead of for every averaged field at
    every time step as OpenFOAM's dual averaging does. The summation is the
    same as OpenFOAM's, so the volumes are the same to the last bit.

SourceFiles
    dualMeshVolumes.C

\*---------------------------------------------------------------------------*/

#ifndef dualMeshVolumes_H
#define dualMeshVolumes_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class dualMeshVolumes
:
    public MeshObject<fvMesh, MoveableMeshObject, dualMeshVolumes>
{
    //- The volume of the dual cell of each point
    scalarField volumeDual_;

    //- Compute the volumes
    void calculate();

public:

    //- Runtime type information
    TypeName("dualMeshVolumes");

    //- Construct for a mesh
    explicit dualMeshVolumes(const fvMesh& mesh);

    //- Destructor
    virtual ~dualMeshVolumes() = default;

    //- The dual volume of each point
    const scalarField& volumeDual() const
    {
        return volumeDual_;
    }

    //- Recompute after the points moved
    virtual bool movePoints();
};


} // End namespace Foam

#endif

// ************************************************************************* //
