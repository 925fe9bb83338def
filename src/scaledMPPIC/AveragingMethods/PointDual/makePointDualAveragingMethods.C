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

Description
    Adds dualPoints to OpenFOAM's scalar and vector averaging methods.

\*---------------------------------------------------------------------------*/

#include "PointDual.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makePointDual(Type)                                                    \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::AveragingMethods::PointDual<Foam::Type>,                         \
        0                                                                      \
    );                                                                         \
    Foam::AveragingMethod<Foam::Type>::adddictionaryConstructorToTable         \
    <                                                                          \
        Foam::AveragingMethods::PointDual<Foam::Type>                          \
    > addPointDual##Type##ConstructorToTable_;

makePointDual(scalar);
makePointDual(vector);

// ************************************************************************* //
