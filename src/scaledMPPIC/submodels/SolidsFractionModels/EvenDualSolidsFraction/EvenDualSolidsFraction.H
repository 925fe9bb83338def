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
    Foam::SolidsFractionModels::EvenDualSolidsFraction

Description
    The solids volume fraction deposited through the dual mesh as `dual`
    does (each parcel's volume spread onto the points of its tetrahedron by
    its barycentric weights), but passed back from each point to the cells
    around it in proportion to each cell's volume over its number of
    points, not to the volumes of its tetrahedra at that point
    (dualDeposition, the even shares): no diagonal of a face triangulation
    is weighed twice on the way back to the cells. A diagnostic of the
    mesh's orientation against `dual`: continuous as parcels move, and the
    solid volume is conserved.

Usage
    \verbatim
    solution
    {
        solidsFraction  evenDual;
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef EvenDualSolidsFraction_H
#define EvenDualSolidsFraction_H

#include "SolidsFractionModel.H"
#include "dualDeposition.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SolidsFractionModels
{

template<class CloudType>
class EvenDualSolidsFraction
:
    public SolidsFractionModel<CloudType>
{
public:

    //- Runtime type information
    TypeName("evenDual");

    explicit EvenDualSolidsFraction(const CloudType& owner)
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
