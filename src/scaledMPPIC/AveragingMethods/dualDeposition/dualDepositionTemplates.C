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

#include "extrapolatedCalculatedFvPatchFields.H"

template<class CloudType>
Foam::tmp<Foam::volScalarField>
Foam::dualDeposition::solidsFraction
(
    const CloudType& cloud,
    const bool even
) const
{
    scalarField cellVolume(mesh_.nCells(), Zero);
    scalarField pointVolume(mesh_.nPoints(), Zero);

    for (const typename CloudType::parcelType& p : cloud)
    {
        add
        (
            p.coordinates(),
            p.currentTetIndices(),
            p.nParticle()*p.volume(),
            cellVolume,
            pointVolume
        );
    }

    tmp<volScalarField> ttheta
    (
        new volScalarField
        (
            IOobject
            (
                cloud.name() + ":theta",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(dimless, Zero),
            extrapolatedCalculatedFvPatchScalarField::typeName
        )
    );
    ttheta.ref().primitiveFieldRef() =
        fraction(cellVolume, pointVolume, even);
    ttheta.ref().correctBoundaryConditions();
    return ttheta;
}


// ************************************************************************* //
