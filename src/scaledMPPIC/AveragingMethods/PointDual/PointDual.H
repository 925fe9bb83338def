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
    Foam::AveragingMethods::PointDual

Description
    The dual averaging with the points' kernels only (a wider deposition
    kernel for parcels that fill a large share of a cell). In the dual
    averaging (dualCached) a parcel at a cell centre deposits its whole
    volume on the cell-centre node, whose kernel is the cell's own
    tetrahedra (a quarter of the cell's volume): with phi_1 = n_p V_p/V_c
    = 0.5 one parcel there adds 2 to the node's eps_s and the whole phi_1
    to the cell the gas sees. Here the cell-centre share w0 of a parcel is
    passed on to the cell's points, in proportion to the cell volume their
    tetrahedra hold, V_ck/sum_k' V_ck', and the cell-centre value is then
    the same weighted mean of the point values:
        x_k = ( sum_p w_i(k),p q_p + sum_c (V_ck/V_c,3) sum_p w0_p q_p )
              / (V_k/3)
        x_c = sum_k (V_ck/V_c,3) x_k
    with V_k the dual volume of point k (dualMeshVolumes), V_c,3 = sum_k
    V_ck (three times the cell volume) and q_p the parcel's deposit; V_k/3
    is the kernel volume of a point, so a uniform bed gives a uniform
    field, and the deposits are conserved. On a uniform quadrilateral grid
    a parcel at a cell centre spreads over 3 x 3 cells (1/4 in its own);
    a parcel at a point over the 2 x 2 around it, as before. The cell
    values equal the solids fraction that solidsFraction dualPoints gives
    the gas (dualDeposition with pointsOnly). Interpolation and gradients
    are those of the dual averaging, on the same nodes.
    The physics and where it is needed: doc/physics.md section 2.

Usage
    In constant/cloudProperties, both together:
    \verbatim
    solution
    {
        averagingMethod dualPoints;
        solidsFraction  dualPoints;
    }
    \endverbatim

SourceFiles
    PointDual.C

\*---------------------------------------------------------------------------*/

#ifndef PointDual_H
#define PointDual_H

#include "CachedDual.H"
#include "dualDeposition.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace AveragingMethods
{

template<class Type>
class PointDual
:
    public CachedDual<Type>
{
    // Private data

        //- The cells' points and the cell-to-point weights
        const dualDeposition& deposition_;


    // Private Member Functions

        //- The cell values from the point values
        void cellsFromPoints();


public:

    //- Runtime type information
    TypeName("dualPoints");


    // Constructors

        //- Construct from components
        PointDual
        (
            const IOobject& io,
            const dictionary& dict,
            const fvMesh& mesh
        );

        //- Construct copy
        PointDual(const PointDual<Type>& am);

        //- Construct and return a clone
        virtual autoPtr<AveragingMethod<Type>> clone() const
        {
            return autoPtr<AveragingMethod<Type>>
            (
                new PointDual<Type>(*this)
            );
        }


    //- Destructor
    virtual ~PointDual() = default;


    // Member Functions

        //- Add a value at a position: all of it on points
        void add
        (
            const barycentric& coordinates,
            const tetIndices& tetIs,
            const Type& value
        );

        //- Calculate the average
        void average();

        //- Calculate the weighted average
        void average(const AveragingMethod<scalar>& weight);
};


} // End namespace AveragingMethods
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "PointDual.C"
#endif

#endif

// ************************************************************************* //
