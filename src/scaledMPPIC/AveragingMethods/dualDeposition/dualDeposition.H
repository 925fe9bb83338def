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
    Foam::dualDeposition

Description
    The solids volume fraction of the cells from the parcels, deposited
    through the dual mesh so that it is continuous in the parcels' positions
    and conserves their volume.

    OpenFOAM's MP-PIC gives the gas the cell sum: a parcel's whole volume
    n_p V_p is in the cell that holds it. When a parcel crosses a face, a
    fraction phi_1 = n_p V_p/V_cell jumps from one cell to the next in one
    time step, and the gas continuity equation (paper Eq. 20) sees a source
    d(eps_g)/dt = phi_1/dt there, and the inlet pressure jumps from step to
    step. Here a parcel in the tetrahedron (cell
    centre, face triangle) with barycentric coordinates (w0, w1, w2, w3)
    gives w0 n_p V_p to its cell and w_i n_p V_p to the triangle's points
    (the weights of OpenFOAM's dual averaging); each point then passes its
    volume to the cells around it in proportion to their share of its dual
    volume. w0 vanishes on the face, so a parcel crossing it moves its volume
    continuously; the shares at each point sum to one, so the cells hold the
    parcels' volume exactly:

        eps_s,c = ( sum_p w0_p n_p V_p  +  sum_k s_ck P_k ) / V_c,
        P_k = sum_p w_i(k),p n_p V_p,   s_ck = V_ck / sum_c' V_c'k

    with V_ck the volume of the tetrahedra of cell c that have point k as a
    vertex (their sum over c is the dual volume of k, dualMeshVolumes).
    The shares depend on the mesh only and are computed once. In parallel
    the point volumes are summed over the processors before they are passed
    on.

    The even shares (evenDual): s_ck = (V_c/n_c) / sum_c' (V_c'/n_c'), each
    cell's volume split equally among its n_c points. The tetrahedra's
    volumes weigh the two points of each face triangle's diagonal twice: on
    a hex mesh from blockMesh every front and back face has the same
    diagonal, so each cell takes more from the two points of that diagonal
    than from the other two, a skew that turns with the mesh. The even
    shares weigh no diagonal twice; the deposition onto the points is the
    same.

SourceFiles
    dualDeposition.C
    dualDepositionTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef dualDeposition_H
#define dualDeposition_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "volFields.H"
#include "barycentric.H"
#include "tetIndices.H"

namespace Foam
{

class dualDeposition
:
    public MeshObject<fvMesh, MoveableMeshObject, dualDeposition>
{
    // Private data

        //- For each cell, the points of its tetrahedra
        labelListList cellPoints_;

        //- For each cell, its share of each of those points' dual volume
        List<scalarList> shares_;

        //- The same with each cell's volume split equally among its points
        List<scalarList> evenShares_;


    // Private Member Functions

        void calculate();


public:

    TypeName("dualDeposition");

    explicit dualDeposition(const fvMesh& mesh);

    virtual ~dualDeposition() = default;


    // Member Functions

        //- Deposit the volume of one parcel on cell and point volumes
        inline void add
        (
            const barycentric& coordinates,
            const tetIndices& tetIs,
            const scalar volume,
            scalarField& cellVolume,
            scalarField& pointVolume
        ) const
        {
            const triFace triIs(tetIs.faceTriIs(mesh_));
            cellVolume[tetIs.cell()] += coordinates[0]*volume;
            for (label i = 0; i < 3; ++i)
            {
                pointVolume[triIs[i]] += coordinates[i+1]*volume;
            }
        }

        //- Pass the point volumes (summed over processors here) on to the
        //  cells and return the cells' volume fraction
        tmp<scalarField> fraction
        (
            const scalarField& cellVolume,
            scalarField& pointVolume,
            const bool even = false
        ) const;

        //- The solids volume fraction of the parcels of a cloud (with the
        //  even shares if even)
        template<class CloudType>
        tmp<volScalarField> solidsFraction
        (
            const CloudType& cloud,
            const bool even = false
        ) const;

        virtual bool movePoints();
};


} // End namespace Foam

#ifdef NoRepository
    #include "dualDepositionTemplates.C"
#endif

#endif

// ************************************************************************* //
