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
    Foam::ScalingModels::Similarity

Description
    The scaled MP-PIC of the paper (m = 1): the solid-pressure gradient on a
    parcel is divided by k = n_p^(1/3),

        (grad p_s)_CG = (grad p_s)_O / k                     (paper Eq. 35)

    from a contact force scaling as k^2 (Eq. 12) and N_c,CG = N_c,O/k^3
    (Eq. 33); the parcel equation of motion is Eq. 43.

Usage
    \verbatim
    subModels
    {
        scalingModel    similarity;
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef Similarity_H
#define Similarity_H

#include "ScalingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ScalingModels
{

template<class CloudType>
class Similarity
:
    public ScalingModel<CloudType>
{

public:

    //- Runtime type information
    TypeName("similarity");

    Similarity(const dictionary& dict, CloudType& owner)
    :
        ScalingModel<CloudType>(dict, owner, typeName)
    {}

    Similarity(const Similarity<CloudType>& sm) = default;

    virtual autoPtr<ScalingModel<CloudType>> clone() const
    {
        return autoPtr<ScalingModel<CloudType>>(new Similarity<CloudType>(*this));
    }

    //- m = 1: the factor is 1/k
    virtual scalar exponent() const
    {
        return 1;
    }
};


} // End namespace ScalingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
