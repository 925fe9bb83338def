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
    Foam::parcelFill

Description
    How large the parcels of a cloud are for its grid, over all processors:
    the largest fill of one parcel

        phi_1 = n_p V_p / V_cell,

    with the n_p, d_p and cell size (solvedCellSize) of that parcel, the
    largest equivalent diameter k d_p (k = n_p^(1/3), paper Eq. 31) against
    the size of its cell, and the mean number of parcels in the cells that
    hold any. At the start (the packed bed) that is the emulsion's parcels
    per cell, about eps_s/phi_1: the figure the error against n_p = 1
    followed on the reference bed at k 3 to 5 (doc/physics.md section 5).
    The one place where these figures are computed: the scaling report of
    the cloud and the divergence guard's diagnosis read them from here.

Usage
    \verbatim
    const parcelFill fill(cloud);
    if (fill.phi1 > parcelFill::unstableFill) ...
    Info<< fill.diagnosis() << endl;
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef parcelFill_H
#define parcelFill_H

#include "solvedCellSize.H"
#include "string.H"
#include "OStringStream.H"
#include "bitSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class parcelFill
{
public:

    //- The largest supported fill (doc/physics.md section 5 has the
    //  evidence)
    static constexpr scalar unstableFill = 0.2;

    //- The number of parcels (0: none of the figures below is set)
    label nParcels;

    //- The largest fill of one parcel, and that parcel's n_p, d_p and
    //  cell size
    scalar phi1;
    scalar nParticle;
    scalar d;
    scalar cellSize;

    //- The largest k d_p / cell size of any parcel
    scalar largestSizeRatio;

    //- The mean number of parcels in the cells that hold any
    scalar parcelsPerCell;


    //- Construct from the parcels of the cloud (collective in parallel)
    template<class CloudType>
    explicit parcelFill(const CloudType& cloud);


    //- k d_p of the fullest parcel
    scalar equivalentDiameter() const
    {
        return cbrt(nParticle)*d;
    }

    //- Whether the fullest parcel is large enough for its cell to be the
    //  likely cause of a divergence
    bool suspect() const
    {
        return phi1 > unstableFill || equivalentDiameter() > 0.5*cellSize;
    }

    //- A sentence on the fullest parcel, and advice when it is suspect
    string diagnosis() const
    {
        if (nParcels == 0)
        {
            return "the cloud holds no parcels";
        }
        OStringStream os;
        os  << "the fullest parcel (n_p " << nParticle << ", d_p " << d
            << " m) fills phi_1 = " << phi1 << " of its cell; its size"
            << " k d_p = " << equivalentDiameter() << " m is "
            << equivalentDiameter()/cellSize << " of the cell size "
            << cellSize << " m.";
        if (suspect())
        {
            os  << " Parcels that large for the grid are the likely cause"
                << " (phi_1 above about " << unstableFill << " was unstable"
                << " here): lower n_p or coarsen the grid";
        }
        return os.str();
    }
};


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
parcelFill::parcelFill(const CloudType& cloud)
:
    nParcels(returnReduce(cloud.size(), sumOp<label>())),
    phi1(-1),
    nParticle(0),
    d(0),
    cellSize(0),
    largestSizeRatio(0),
    parcelsPerCell(0)
{
    const auto& mesh = cloud.mesh();
    bitSet occupied(mesh.nCells());
    for (const auto& p : cloud)
    {
        occupied.set(p.cell());
        const scalar h = solvedCellSize(mesh, p.cell());
        const scalar phi = p.nParticle()*p.volume()/mesh.V()[p.cell()];
        if (phi > phi1)
        {
            phi1 = phi;
            nParticle = p.nParticle();
            d = p.d();
            cellSize = h;
        }
        largestSizeRatio = max(largestSizeRatio, cbrt(p.nParticle())*p.d()/h);
    }

    // The figures of the rank with the fullest parcel
    const scalar phiGlobal = returnReduce(phi1, maxOp<scalar>());
    vector fullest =
        (phi1 == phiGlobal) ? vector(nParticle, d, cellSize) : vector::zero;
    reduce(fullest, maxOp<vector>());
    phi1 = max(phiGlobal, 0);
    nParticle = fullest.x();
    d = fullest.y();
    cellSize = fullest.z();
    reduce(largestSizeRatio, maxOp<scalar>());

    const label nOccupied = returnReduce(occupied.count(), sumOp<label>());
    parcelsPerCell = nOccupied ? scalar(nParcels)/nOccupied : 0;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
