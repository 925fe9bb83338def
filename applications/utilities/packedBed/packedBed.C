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

Application
    packedBed

Group
    grpPreProcessingUtilities

Description
    Writes the parcels of a packed bed at rest, the initial state of a
    bubbling bed: the parcel positions file that the cloud's manualInjection
    model (named in system/packedBedDict) reads.

    The bed fills the mesh's width and depth from its bottom up to bedHeight
    at solids volume fraction alphaS. The number of particles per parcel
    n_p (nParticle) and the particle diameter d_p (the fixedValue
    sizeDistribution) are read from that injection model in the cloud's
    constant/<cloud>Properties, so that they are set in one place:

        parcels = alphaS V_bed / (n_p pi d_p^3/6)

    Parcels sit on a lattice of about square spacing, each moved by up to
    0.4 of the spacing at random (seeded: the same bed every time), at
    mid-depth in a pseudo-2-D case.

    With loadField, it also writes that cell field to the start time: the
    expected work of each cell, 1 + parcelCost (parcels in the cell), for
    decomposePar's weightField, so that METIS balances the parcels (which
    sit in the lower part of the bed) and not the cells alone.

    A fluidized bed expands: its parcels move into the cells above the
    packed bed, and a decomposition balanced on the packed bed is not
    balanced on the running one. With loadHeight, the parcels' work is
    spread evenly, by volume, over the cells whose centres lie below that
    height instead: a height of the expanded bed, e.g. twice the height
    below which the running bed holds half its solids.

Usage
    packedBed

    system/packedBedDict:
    \verbatim
    cloud           kinematicCloud;     // reads constant/<cloud>Properties
    injectionModel  initialBed;         // its manualInjection model
    bedHeight       0.5;                // m, from the bottom of the mesh
    alphaS          0.55;               // solids volume fraction
    seed            1;
    loadField       parcelLoad;         // optional: cell weights, and
    parcelCost      1;                  // a parcel's work against a cell's
    loadHeight      0.6;                // optional: m, of the expanded bed
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "vectorIOField.H"
#include "Random.H"
#include "meshSearch.H"
#include "packingLimit.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write the parcel positions of a packed bed (system/packedBedDict)"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const IOdictionary bedDict
    (
        IOobject
        (
            "packedBedDict",
            runTime.system(),
            mesh,
            IOobject::MUST_READ
        )
    );

    const scalar bedHeight = bedDict.get<scalar>("bedHeight");
    const scalar alphaS = bedDict.get<scalar>("alphaS");
    const label seed = bedDict.getOrDefault<label>("seed", 1);
    const word injectorName(bedDict.get<word>("injectionModel"));
    const word cloudName(bedDict.get<word>("cloud"));

    // The injection model that reads the positions: n_p, d_p, file name
    const IOdictionary cloudDict
    (
        IOobject
        (
            cloudName + "Properties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ
        )
    );
    const dictionary& injector =
        cloudDict.subDict("subModels").subDict("injectionModels")
       .subDict(injectorName);
    const scalar nParticle = injector.get<scalar>("nParticle");
    const word positionsFile(injector.get<word>("positionsFile"));
    const dictionary& sizeDict = injector.subDict("sizeDistribution");
    const scalar d =
        sizeDict.subDict("fixedValueDistribution").get<scalar>("value");

    if (!(nParticle > 0) || !(d > 0))
    {
        FatalIOErrorInFunction(injector)
            << "nParticle " << nParticle << " and the fixedValue diameter "
            << d << " of " << injector.name() << " must be positive"
            << exit(FatalIOError);
    }

    const boundBox& bb = mesh.bounds();
    if (!(alphaS > 0 && alphaS < 1))
    {
        FatalIOErrorInFunction(bedDict)
            << "alphaS " << alphaS << ": the solids volume fraction must lie"
            << " in (0, 1)" << exit(FatalIOError);
    }
    // A bed packed at or above the packing model's limit starts over-packed
    fileName stressDict;
    const scalar alphaPacked =
        packingLimit(cloudDict.subDict("subModels"), 1, &stressDict);
    if (!(alphaS < alphaPacked))
    {
        FatalIOErrorInFunction(bedDict)
            << "alphaS " << alphaS << " is not below alphaPacked "
            << alphaPacked << " of the packing model (" << stressDict
            << "): the bed would start over-packed" << exit(FatalIOError);
    }
    if (!(bedHeight > 0 && bedHeight <= bb.span().y()))
    {
        FatalIOErrorInFunction(bedDict)
            << "bedHeight " << bedHeight << " m: must lie in (0, "
            << bb.span().y() << "], the height of the mesh"
            << exit(FatalIOError);
    }

    const scalar width = bb.span().x();
    const scalar depth = bb.span().z();
    const scalar Vp = constant::mathematical::pi/6.0*pow3(d);
    const label n = std::round(alphaS*width*bedHeight*depth/(nParticle*Vp));

    if (n < 1)
    {
        FatalIOErrorInFunction(injector)
            << "No parcel fits: nParticle " << nParticle << " is too large"
            << " for the bed" << exit(FatalIOError);
    }

    // A lattice of about square spacing, jittered
    const scalar h = Foam::sqrt(width*bedHeight/scalar(n));
    const label nx = max(label(1), label(std::round(width/h)));
    const label ny = (n + nx - 1)/nx;
    const scalar dx = width/nx;
    const scalar dy = bedHeight/ny;

    Random rnd(seed);
    vectorIOField positions
    (
        IOobject
        (
            positionsFile,
            runTime.constant(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        n
    );

    label i = 0;
    for (label j = 0; j < ny && i < n; ++j)
    {
        for (label k = 0; k < nx && i < n; ++k)
        {
            positions[i++] = vector
            (
                bb.min().x() + (k + 0.5 + 0.8*(rnd.sample01<scalar>() - 0.5))*dx,
                bb.min().y() + (j + 0.5 + 0.8*(rnd.sample01<scalar>() - 0.5))*dy,
                bb.min().z() + 0.5*depth
            );
        }
    }

    positions.write();

    word loadName;
    if (bedDict.readIfPresent("loadField", loadName))
    {
        const scalar parcelCost = bedDict.get<scalar>("parcelCost");
        volScalarField load
        (
            IOobject
            (
                loadName,
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensionedScalar("one", dimless, 1.0),
            zeroGradientFvPatchScalarField::typeName
        );
        scalar loadHeight = 0;
        if (bedDict.readIfPresent("loadHeight", loadHeight))
        {
            if (!(loadHeight >= bedHeight && loadHeight <= bb.span().y()))
            {
                FatalIOErrorInFunction(bedDict)
                    << "loadHeight " << loadHeight << " m: must lie in ["
                    << bedHeight << ", " << bb.span().y() << "], from the"
                    << " static bed's height to the mesh's (a height of the"
                    << " expanded bed)" << exit(FatalIOError);
            }
            // The parcels' work spread over the expanded bed, by volume
            const scalarField& V = mesh.V();
            const vectorField& C = mesh.C();
            scalar Vload = 0;
            forAll(C, celli)
            {
                if (C[celli].y() - bb.min().y() < loadHeight)
                {
                    Vload += V[celli];
                }
            }
            if (!(Vload > 0))
            {
                FatalIOErrorInFunction(bedDict)
                    << "loadHeight " << loadHeight << " m: no cell centre"
                    << " lies below it" << exit(FatalIOError);
            }
            forAll(C, celli)
            {
                if (C[celli].y() - bb.min().y() < loadHeight)
                {
                    load[celli] += parcelCost*n*V[celli]/Vload;
                }
            }
            Info<< "packedBed: cell weights 1 + " << parcelCost
                << " per parcel, the parcels spread over the cells below "
                << loadHeight << " m";
        }
        else
        {
            const meshSearch search(mesh);
            for (const point& p : positions)
            {
                const label celli = search.findCell(p);
                if (celli >= 0)
                {
                    load[celli] += parcelCost;
                }
            }
            Info<< "packedBed: cell weights 1 + " << parcelCost
                << " per parcel in its cell";
        }
        load.write();
        Info<< ", written to " << load.objectPath() << nl << endl;
    }

    Info<< "packedBed: " << n << " parcels of " << nParticle
        << " particles (d_p " << d << " m), bed " << bedHeight
        << " m at alphaS " << alphaS << nl
        << "    solids volume " << n*nParticle*Vp << " m3 in a bed of "
        << width*bedHeight*depth << " m3" << nl
        << "    written to " << positions.objectPath() << nl << endl;

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
