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
    Foam::HdModels::tableHd

Description
    The heterogeneity index H_d as a function of the gas volume fraction
    alone, an OpenFOAM Function1 (table, polynomial, csvFile ...), checked
    over 0 < eps_g <= 1. The tutorials' H_d tables are written by
    bin/HdTwoPhase.

Usage
    \verbatim
    HdModel
    {
        type        table;
        Hd          table
        (
            (0.40  1.0)
            (0.45  1.0)
            (0.60  0.2)
            (1.00  1.0)
        );
    }
    \endverbatim

SourceFiles
    tableHd.C

\*---------------------------------------------------------------------------*/

#ifndef tableHd_H
#define tableHd_H

#include "HdModel.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace HdModels
{

class tableHd
:
    public HdModel
{
    //- H_d of eps_g
    autoPtr<Function1<scalar>> Hd_;

public:

    //- Runtime type information
    TypeName("table");

    //- Construct from dictionary
    explicit tableHd(const dictionary& dict);

    //- Construct copy
    tableHd(const tableHd& m)
    :
        HdModel(m),
        Hd_(m.Hd_->clone().ptr())
    {}

    //- Construct and return a clone
    virtual autoPtr<HdModel> clone() const
    {
        return autoPtr<HdModel>(new tableHd(*this));
    }

    //- H_d
    virtual scalar Hd(const scalar alphac, const scalar) const
    {
        return Hd_->value(alphac);
    }
};


} // End namespace HdModels
} // End namespace Foam

#endif

// ************************************************************************* //
