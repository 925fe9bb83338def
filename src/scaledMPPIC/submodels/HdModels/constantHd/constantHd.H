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
    Foam::HdModels::constantHd

Description
    A constant heterogeneity index H_d. With value 1 the EMMSBubbling drag is
    the plain Ergun/Wen-Yu (Ding-Gidaspow) drag.

Usage
    \verbatim
    HdModel
    {
        type        constant;
        value       1;          // finite, > 0
    }
    \endverbatim

SourceFiles
    constantHd.C

\*---------------------------------------------------------------------------*/

#ifndef constantHd_H
#define constantHd_H

#include "HdModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace HdModels
{

class constantHd
:
    public HdModel
{
    //- The value of H_d
    scalar value_;

public:

    //- Runtime type information
    TypeName("constant");

    //- Construct from dictionary
    explicit constantHd(const dictionary& dict);

    //- Construct and return a clone
    virtual autoPtr<HdModel> clone() const
    {
        return autoPtr<HdModel>(new constantHd(*this));
    }

    //- H_d
    virtual scalar Hd(const scalar, const scalar) const
    {
        return value_;
    }
};


} // End namespace HdModels
} // End namespace Foam

#endif

// ************************************************************************* //
