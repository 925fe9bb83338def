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
    Foam::SolidsFractionModels::CellSolidsFraction

Description
    The solids volume fraction of OpenFOAM's MPPIC solvers: each parcel's
    volume n_p V_p in the cell that holds it, divided by the cell volume
    (KinematicCloud::theta()).

Usage
    \verbatim
    solution
    {
        solidsFraction  cell;
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef CellSolidsFraction_H
#define CellSolidsFraction_H

#include "SolidsFractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SolidsFractionModels
{

template<class CloudType>
class CellSolidsFraction
:
    public SolidsFractionModel<CloudType>
{
public:

    //- Runtime type information
    TypeName("cell");

    explicit CellSolidsFraction(const CloudType& owner)
    :
        SolidsFractionModel<CloudType>(owner)
    {}

    virtual tmp<volScalarField> solidsFraction() const
    {
        return this->owner().theta();
    }
};


} // End namespace SolidsFractionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
