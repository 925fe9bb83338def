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
    Adds dualCached to OpenFOAM's scalar and vector averaging methods.

\*---------------------------------------------------------------------------*/

#include "CachedDual.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeCachedDual(Type)                                                   \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::AveragingMethods::CachedDual<Foam::Type>,                        \
        0                                                                      \
    );                                                                         \
    Foam::AveragingMethod<Foam::Type>::adddictionaryConstructorToTable         \
    <                                                                          \
        Foam::AveragingMethods::CachedDual<Foam::Type>                         \
    > addCachedDual##Type##ConstructorToTable_;

makeCachedDual(scalar);
makeCachedDual(vector);

// ************************************************************************* //
