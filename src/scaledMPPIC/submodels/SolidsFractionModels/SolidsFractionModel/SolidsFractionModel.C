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

#include "SolidsFractionModel.H"

// * * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

template<class CloudType>
Foam::autoPtr<Foam::SolidsFractionModel<CloudType>>
Foam::SolidsFractionModel<CloudType>::New(const CloudType& owner)
{
    const dictionary& dict = owner.solution().dict();
    const word modelType(dict.getOrDefault<word>(typeName, "cell"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << typeName << " " << modelType << " in the"
            << " solution dictionary of the cloud (" << dict.name() << ")."
            << nl << "Valid " << typeName << " types: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << " (cell: each parcel in the cell holding it, as OpenFOAM;"
            << " dual: deposited through the dual mesh)"
            << exit(FatalIOError);
    }

    Info<< "Selecting " << typeName << " " << modelType << endl;

    return autoPtr<SolidsFractionModel<CloudType>>(cstrIter()(owner));
}


// ************************************************************************* //
