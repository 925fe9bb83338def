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

#include "divergenceGuard.H"
#include "Time.H"
#include "coupledFvPatchFields.H"
#include "solvedCellSize.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::divergenceGuard::readPositive
(
    const word& key,
    const scalar deflt
) const
{
    const scalar value = dict_.getOrDefault<scalar>(key, deflt);
    if (!(value > 0))
    {
        FatalIOErrorInFunction(dict_)
            << key << " " << value << ": must be positive"
            << exit(FatalIOError);
    }
    return value;
}


Foam::tmp<Foam::scalarField> Foam::divergenceGuard::stencilSizes() const
{
    auto tcount = tmp<scalarField>::New(mesh_.nCells(), 1.0);
    scalarField& count = tcount.ref();

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    forAll(nei, facei)
    {
        count[own[facei]] += 1;
        count[nei[facei]] += 1;
    }
    for (const fvPatch& patch : mesh_.boundary())
    {
        if (patch.coupled())
        {
            for (const label celli : patch.faceCells())
            {
                count[celli] += 1;
            }
        }
    }
    return tcount;
}


Foam::tmp<Foam::scalarField> Foam::divergenceGuard::smoothed
(
    const volScalarField& theta
) const
{
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();

    auto tsum = tmp<scalarField>::New(theta.primitiveField());
    scalarField& sum = tsum.ref();

    forAll(nei, facei)
    {
        sum[own[facei]] += theta[nei[facei]];
        sum[nei[facei]] += theta[own[facei]];
    }

    // Neighbours on other processors
    forAll(theta.boundaryField(), patchi)
    {
        const fvPatchScalarField& pf = theta.boundaryField()[patchi];
        if (pf.coupled())
        {
            const scalarField nbr(pf.patchNeighbourField());
            const labelUList& cells = pf.patch().faceCells();
            forAll(cells, i)
            {
                sum[cells[i]] += nbr[i];
            }
        }
    }

    sum /= stencilSize_;
    return tsum;
}


Foam::scalar Foam::divergenceGuard::defaultPackingTolerance
(
    const dictionary& subModels
)
{
    // stressGradient holds the packing limit; the others let dense spots
    // pass it (measured: see the header)
    const word model = subModels.getOrDefault<word>("packingModel", "none");
    return (model == "stressGradient") ? 0.15 : 0.35;
}


Foam::scalar Foam::divergenceGuard::cellSize(const label celli) const
{
    return solvedCellSize(mesh_, celli);
}


void Foam::divergenceGuard::fail
(
    const string& what,
    const string& cause
) const
{
    Time& runTime = const_cast<Time&>(mesh_.time());

    Info<< nl << "divergenceGuard: " << what.c_str() << nl
        << "    Writing the state at time " << runTime.timeName()
        << " for inspection" << nl << endl;
    runTime.writeNow();

    FatalErrorInFunction
        << "The run diverged at time " << runTime.timeName() << ": "
        << what.c_str() << "." << nl << "    " << cause.c_str() << nl
        << "    The state is written in time " << runTime.timeName()
        << "; the thresholds are in "
        << runTime.controlDict().name().c_str()
        << "/divergenceGuard." << exit(FatalError);
}


// ************************************************************************* //
