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
    Test-EMMSBubblingDrag

Description
    Unit check of the EMMSBubbling drag: builds the case's cloud, finds its
    EMMSBubbling particle force and writes, for every gas volume fraction
    and particle Reynolds number of the lists in
    system/EMMSBubblingDragTest { alphac (...); Re (...); d ...; mu ...; },
    the homogeneous drag per particle volume and H_d to
    postProcessing/EMMSBubblingDrag/drag.dat as
        alphac Re homogeneousSp/V Hd

Usage
    Test-EMMSBubblingDrag

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "basicScaledMPPICCloud.H"
#include "EMMSBubblingDragForce.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    // the solver's own gas fields and cloud (kinematicCloud)
        #include "createControl.H"
        #include "createFields.H"
        auto& cloud = kinematicCloud;

    typedef EMMSBubblingDragForce<basicScaledMPPICCloud::kinematicCloudType>
        dragType;

    const dragType* drag = nullptr;
    for (const auto& f : cloud.forces())
    {
        if (isA<dragType>(f))
        {
            drag = &refCast<const dragType>(f);
        }
    }
    if (!drag)
    {
        FatalErrorInFunction
            << "No EMMSBubbling force in the cloud's particleForces"
            << exit(FatalError);
    }

    const IOdictionary testDict
    (
        IOobject
        (
            "EMMSBubblingDragTest",
            runTime.system(),
            mesh,
            IOobject::MUST_READ
        )
    );
    const scalarList alphas(testDict.get<scalarList>("alphac"));
    const scalarList Res(testDict.get<scalarList>("Re"));
    const scalar d = testDict.get<scalar>("d");
    const scalar mu = testDict.get<scalar>("mu");

    const fileName dir(runTime.globalPath()/"postProcessing"/"EMMSBubblingDrag");
    mkDir(dir);
    OFstream os(dir/"drag.dat");
    os.precision(17);
    for (const scalar alphac : alphas)
    {
        for (const scalar Re : Res)
        {
            os  << alphac << ' ' << Re << ' '
                << drag->homogeneousSp(1, alphac, Re, d, mu) << ' '
                << drag->Hd().Hd(alphac, Re) << nl;
        }
    }
    Info<< "Wrote " << alphas.size()*Res.size() << " values to "
        << os.name() << nl << "End\n" << endl;

    return 0;
}


// ************************************************************************* //
