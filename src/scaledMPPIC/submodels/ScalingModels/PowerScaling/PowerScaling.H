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
    Foam::ScalingModels::PowerScaling

Description
    The inter-particle force divided by k^m with a user exponent m >= 0:
    m = 0 is the classic MP-PIC (none), m = 1 the paper's similarity scaling
    (Eq. 35). A negative or non-finite exponent is rejected when read.

Usage
    \verbatim
    subModels
    {
        scalingModel    power;
        powerCoeffs
        {
            exponent    1;      // m: finite, >= 0
        }
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef PowerScaling_H
#define PowerScaling_H

#include "ScalingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ScalingModels
{

template<class CloudType>
class PowerScaling
:
    public ScalingModel<CloudType>
{

    // Private data

        //- The exponent m
        scalar exponent_;

public:

    //- Runtime type information
    TypeName("power");

    PowerScaling(const dictionary& dict, CloudType& owner)
    :
        ScalingModel<CloudType>(dict, owner, typeName),
        exponent_(0)
    {
        const dictionary& coeffs = dict.subDict(word(typeName) + "Coeffs");
        exponent_ = coeffs.get<scalar>("exponent");

        if (!std::isfinite(exponent_) || exponent_ < 0)
        {
            FatalIOErrorInFunction(coeffs)
                << "Invalid exponent " << exponent_ << " in subModels/"
                << coeffs.dictName() << nl;
            this->whereToLook(FatalIOError, coeffs);
            FatalIOError
                << "    The power scaling model divides the inter-particle"
                << " force by k^exponent:" << nl
                << "    exponent must be finite and >= 0 (0: none,"
                << " 1: similarity)." << exit(FatalIOError);
        }
    }

    PowerScaling(const PowerScaling<CloudType>& sm) = default;

    virtual autoPtr<ScalingModel<CloudType>> clone() const
    {
        return autoPtr<ScalingModel<CloudType>>
        (
            new PowerScaling<CloudType>(*this)
        );
    }

    //- The user exponent m
    virtual scalar exponent() const
    {
        return exponent_;
    }
};


} // End namespace ScalingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
