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
    Foam::SolidsFields

Description
    Eulerian fields of the parcels, updated after every step of the cloud,
    for time averaging by the fieldAverage function object:
      - <cloud>:alphas   solids volume fraction of each cell,
                         sum(n_p V_p)/V_cell over the cell's parcels;
      - <cloud>:alphasU  solids volume flux density, sum(n_p V_p U_p)/V_cell;
      - <cloud>:alphasUDisplacement  the same from how far the parcels moved
                         in the step, sum(n_p V_p dx_p)/(V_cell dt), the
                         packing and damping corrections' moves included.
    The time-averaged particle velocity of the paper's profiles (the
    parcels' volume-weighted mean velocity) is then
    mean(alphasU)/mean(alphas): weighted by the solids present, so that
    instants without parcels in a cell do not count as zero velocity.

    Why two fluxes: OpenFOAM's MPPIC parcel moves with the velocity it had at
    the start of the step, then by a packing (and damping) correction UCorrect,
    which is also added to its velocity. With the particle-stress force of
    stressGradient there is no correction and the two fluxes agree; with
    the explicit packing model they do not, and only the displacement flux
    conserves the solids: across a closed bed's width its mean is zero, the
    end-of-step velocity's was 2.6-2.8 mm/s upward on bed 1 quick.

Usage
    In constant/cloudProperties:
    \verbatim
    cloudFunctions
    {
        solidsFields
        {
            type        solidsFields;
        }
    }
    \endverbatim
    and in system/controlDict a fieldAverage of kinematicCloud:alphas,
    kinematicCloud:alphasU and kinematicCloud:alphasUDisplacement.

SourceFiles
    SolidsFields.C

\*---------------------------------------------------------------------------*/

#ifndef SolidsFields_H
#define SolidsFields_H

#include "CloudFunctionObject.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class SolidsFields
:
    public CloudFunctionObject<CloudType>
{
    // Private data

        //- Solids volume fraction
        autoPtr<volScalarField> alphas_;

        //- Solids volume flux density
        autoPtr<volVectorField> alphasU_;

        //- Solids volume flux density of the parcels' displacements
        autoPtr<volVectorField> alphasUDisplacement_;

        //- The step's displacements so far, n_p V_p dx_p summed by cell
        vectorField moved_;


    // Private Member Functions

        //- Make the fields, registered and written with the case
        void makeFields();


protected:

        //- The fields are written with the case's other fields
        virtual void write()
        {}


public:

    //- Runtime type information
    TypeName("solidsFields");


    // Constructors

        //- Construct from dictionary
        SolidsFields
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        SolidsFields(const SolidsFields<CloudType>& sf);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new SolidsFields<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SolidsFields() = default;


    // Member Functions

        //- Start the step's displacements at zero
        virtual void preEvolve();

        //- Add a parcel's move (every track of the step) to its cell
        virtual void postMove
        (
            typename CloudType::parcelType& p,
            const scalar dt,
            const point& position0,
            bool& keepParticle
        );

        //- Update the fields from the parcels after the cloud moved
        virtual void postEvolve();
};


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SolidsFields.C"
#endif

#endif

// ************************************************************************* //
