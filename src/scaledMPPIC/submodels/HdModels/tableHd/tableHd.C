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

\*---------------------------------------------------------------------------*/

#include "tableHd.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace HdModels
{
    defineTypeNameAndDebug(tableHd, 0);
    addToRunTimeSelectionTable(HdModel, tableHd, dictionary);
}
}


Foam::HdModels::tableHd::tableHd(const dictionary& dict)
:
    HdModel(),
    Hd_(Function1<scalar>::New("Hd", dict))
{
    checkPositive(dict, 1e-3, 1);
}


// ************************************************************************* //
