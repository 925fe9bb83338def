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
    Foam::TrackingLimit

Description
    A stop, not a hang, when a parcel's tracking runs away: a parcel that
    crosses more than maxCellsPerStep cell faces in one tracking pass of a
    step (a gas or a parcel velocity that ran away: OpenFOAM's tracking
    follows it face by face, for hours) is removed there, with a warning
    that names the parcel, its velocity, its cell size and the gas velocity
    there; the divergence guard then stops the run (check "tracking", after
    the step's gas solve, with its status line and verdict). A parcel's
    faces are counted while it is tracked: OpenFOAM moves one parcel to the
    end of its step (or to a processor boundary) before the next. The cloud
    adds this object itself (ScalingCloud).

Usage
    In constant/cloudProperties (default shown: far above the parcel
    Courant numbers of a healthy run, which stay below one, and above what
    a run takes in the step before the divergence guard stops it: in
    OpenFOAM's injectionChannel, whose gas runs away on this install, one
    parcel crossed over 1000 cells in that step):
    \verbatim
    solution
    {
        maxCellsPerStep 10000;
    }
    \endverbatim

SourceFiles
    TrackingLimit.C

\*---------------------------------------------------------------------------*/

#ifndef TrackingLimit_H
#define TrackingLimit_H

#include "CloudFunctionObject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class TrackingLimit
:
    public CloudFunctionObject<CloudType>
{
    // Private data

        //- The most faces a parcel may cross in one tracking pass
        label maxCells_;

        //- The parcel being tracked, and the faces it crossed so far
        const void* parcel_;
        label faces_;

        //- The parcels removed on this processor, and what the first of
        //  them was
        label removed_;
        string first_;


public:

    //- Runtime type information
    TypeName("trackingLimit");


    // Constructors

        //- Construct for the cloud (its solution dictionary)
        explicit TrackingLimit(CloudType& owner);

        //- Copy construct
        TrackingLimit(const TrackingLimit<CloudType>& tl);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new TrackingLimit<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~TrackingLimit() = default;


    // Member Functions

        //- The parcels removed on this processor since the start
        label removed() const
        {
            return removed_;
        }

        //- What the first of them was (empty if none)
        const string& first() const
        {
            return first_;
        }

        //- Nothing to write
        virtual void write()
        {}

        //- Count the faces of the parcel being tracked; remove it past the
        //  limit
        virtual void postFace
        (
            const typename CloudType::parcelType& p,
            bool& keepParticle
        );

        //- A new tracking pass
        virtual void preEvolve();
};


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "TrackingLimit.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
