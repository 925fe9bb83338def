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
    Foam::EscapeAccounting

Description
    The solid mass that leaves through the patches whose patch interaction
    the case declares an escape, so that the divergence guard's mass check
    can tell parcels that left as the user asked from solids that vanished:
      - localInteraction: the patches whose entry has type escape;
      - standardWallInteraction with type escape: the wall patches.
    Every other patch (rebound, stick, and the non-wall patches at which
    OpenFOAM removes parcels under standardWallInteraction or none) is not
    an escape: mass removed there counts as lost. The cloud adds this object
    itself (ScalingCloud), so cases need no entry for it. Its sum is that of
    its own processor, since the start of the run.

    A parcel hitting a patch is reported (postPatch) before the patch
    interaction acts on it; at an escape patch it then always leaves.

Usage
    Nothing to write: ScalingCloud appends it to the cloud's function
    objects. The guard reads escapedMass().

SourceFiles
    EscapeAccounting.C

\*---------------------------------------------------------------------------*/

#ifndef EscapeAccounting_H
#define EscapeAccounting_H

#include "CloudFunctionObject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class EscapeAccounting
:
    public CloudFunctionObject<CloudType>
{
    // Private data

        //- Whether each patch is declared an escape
        boolList escape_;

        //- Solid mass through the escape patches on this processor
        scalar escapedMass_;


    // Private Member Functions

        //- The escape patches of the case's patch interaction model
        boolList escapePatches() const;


public:

    //- Runtime type information
    TypeName("escapeAccounting");


    // Constructors

        //- Construct for the cloud (its subModels dictionary)
        explicit EscapeAccounting(CloudType& owner);

        //- Copy construct
        EscapeAccounting(const EscapeAccounting<CloudType>& ea);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new EscapeAccounting<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~EscapeAccounting() = default;


    // Member Functions

        //- The patches declared an escape
        const boolList& escape() const
        {
            return escape_;
        }

        //- Solid mass that left through them on this processor
        scalar escapedMass() const
        {
            return escapedMass_;
        }

        //- Nothing to write (the guard reports the sum)
        virtual void write()
        {}

        //- Count the mass of a parcel that hits an escape patch
        virtual void postPatch
        (
            const typename CloudType::parcelType& p,
            const polyPatch& pp,
            bool& keepParticle
        );
};


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "EscapeAccounting.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
