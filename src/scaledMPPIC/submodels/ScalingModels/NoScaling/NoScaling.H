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
    Foam::ScalingModels::NoScaling

Description
    The classic MP-PIC: no scaling of the inter-particle force (m = 0).
    Every force on a parcel scales as k^3 (paper Table 1); results equal
    those of OpenFOAM's MPPICFoam.

Usage
    \verbatim
    subModels
    {
        scalingModel    none;
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef NoScaling_H
#define NoScaling_H

#include "ScalingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ScalingModels
{

template<class CloudType>
class NoScaling
:
    public ScalingModel<CloudType>
{

public:

    //- Runtime type information
    TypeName("none");

    NoScaling(const dictionary& dict, CloudType& owner)
    :
        ScalingModel<CloudType>(dict, owner, typeName)
    {}

    NoScaling(const NoScaling<CloudType>& sm) = default;

    virtual autoPtr<ScalingModel<CloudType>> clone() const
    {
        return autoPtr<ScalingModel<CloudType>>(new NoScaling<CloudType>(*this));
    }

    //- m = 0: the factor is 1
    virtual scalar exponent() const
    {
        return 0;
    }
};


} // End namespace ScalingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
