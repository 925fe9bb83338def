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
    Foam::SolidsFractionModels::PointDualSolidsFraction

Description
    The solids volume fraction of the dual deposition with the points'
    kernels only (the wider kernel): each parcel's volume spread onto the
    cell centre and the points of its tetrahedron by its barycentric
    weights, the cell centre's share passed on to the cell's points, and
    every point's volume passed back to the cells around it by their share
    of its dual volume (dualDeposition with pointsOnly). The cell values are
    those of the averaging method dualPoints, which the packing model then
    sees: select both together (checked).

Usage
    \verbatim
    solution
    {
        averagingMethod dualPoints;
        solidsFraction  dualPoints;
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef PointDualSolidsFraction_H
#define PointDualSolidsFraction_H

#include "SolidsFractionModel.H"
#include "dualDeposition.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SolidsFractionModels
{

template<class CloudType>
class PointDualSolidsFraction
:
    public SolidsFractionModel<CloudType>
{
public:

    //- Runtime type information
    TypeName("dualPoints");

    explicit PointDualSolidsFraction(const CloudType& owner)
    :
        SolidsFractionModel<CloudType>(owner)
    {}

    virtual tmp<volScalarField> solidsFraction() const
    {
        return
            dualDeposition::New(this->owner().mesh())
           .solidsFraction(this->owner(), true);
    }
};


} // End namespace SolidsFractionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
