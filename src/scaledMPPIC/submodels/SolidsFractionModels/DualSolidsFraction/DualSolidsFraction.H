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
    Foam::SolidsFractionModels::DualSolidsFraction

Description
    The solids volume fraction deposited through the dual mesh: each
    parcel's volume spread onto the points of its tetrahedron by its
    barycentric weights, divided by the points' dual volumes, and averaged
    back to the cells (dualDeposition). Continuous as parcels move, and the
    solid volume is conserved.

Usage
    \verbatim
    solution
    {
        solidsFraction  dual;
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef DualSolidsFraction_H
#define DualSolidsFraction_H

#include "SolidsFractionModel.H"
#include "dualDeposition.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SolidsFractionModels
{

template<class CloudType>
class DualSolidsFraction
:
    public SolidsFractionModel<CloudType>
{
public:

    //- Runtime type information
    TypeName("dual");

    explicit DualSolidsFraction(const CloudType& owner)
    :
        SolidsFractionModel<CloudType>(owner)
    {}

    virtual tmp<volScalarField> solidsFraction() const
    {
        return
            dualDeposition::New(this->owner().mesh())
           .solidsFraction(this->owner());
    }
};


} // End namespace SolidsFractionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
