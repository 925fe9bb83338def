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
    Foam::ScalingModel

Description
    How the inter-particle (solid-pressure) force on a parcel scales with its
    number of real particles n_p. The packing models multiply the solid
    stress gradient on a parcel by

        factor = 1/k^m,   k = n_p^(1/3)                 (paper Eq. 31, 35, 43)

    taking n_p per parcel (nParticle), so that parcels of different n_p in
    one cloud are each scaled by their own k. This class is the one place
    where that factor is computed; the models below only give m:
      - none:        m = 0, the classic MP-PIC (every force scales as k^3);
      - similarity:  m = 1, the paper's scaled MP-PIC: the contact force
                     scales as k^2 (Eq. 12) and the number of contacts as
                     1/k^3 (Eq. 33), so grad(p_s)_CG = grad(p_s)_O/k (Eq. 35);
      - power:       a user exponent m >= 0.
    Drag, gravity and the gas pressure gradient are not scaled (Eq. 40-42).

    For grid-level packing (implicit) it also gives the cell field of the
    parcel-volume-weighted mean factor; that is exact when n_p is uniform in
    a cell.

Usage
    In constant/cloudProperties:
    \verbatim
    subModels
    {
        scalingModel    similarity;     // none | similarity | power

        // only for power:
        powerCoeffs
        {
            exponent    0.5;            // m >= 0
        }
    }
    \endverbatim
    The keyword is required: a case without it stops with the list of types.

SourceFiles
    ScalingModel.C
    ScalingModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef ScalingModel_H
#define ScalingModel_H

#include "CloudSubModelBase.H"
#include "runTimeSelectionTables.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class ScalingModel Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ScalingModel
:
    public CloudSubModelBase<CloudType>
{
public:

    //- Runtime type information
    TypeName("scalingModel");

    //- Declare runtime constructor selection table
    declareRunTimeSelectionTable
    (
        autoPtr,
        ScalingModel,
        dictionary,
        (
            const dictionary& dict,
            CloudType& owner
        ),
        (dict, owner)
    );


    // Constructors

        //- Construct from the cloud's subModels dictionary
        ScalingModel
        (
            const dictionary& dict,
            CloudType& owner,
            const word& type
        );

        //- Construct copy
        ScalingModel(const ScalingModel<CloudType>& sm);

        //- Construct and return a clone
        virtual autoPtr<ScalingModel<CloudType>> clone() const = 0;


    //- Destructor
    virtual ~ScalingModel() = default;


    //- Selector: the required keyword scalingModel of dict
    static autoPtr<ScalingModel<CloudType>> New
    (
        const dictionary& dict,
        CloudType& owner
    );


    // Member Functions

        //- Where the user finds the dictionary of an error (OpenFOAM
        //  names a dictionary after its file and the entries above it)
        static void whereToLook(Ostream& os, const dictionary& dict)
        {
            os  << "    (in " << dict.name() << ")" << nl;
        }

        //- The exponent m of k in the factor 1/k^m
        virtual scalar exponent() const = 0;

        //- The coarse-graining ratio k = n_p^(1/3) (Eq. 31)
        static scalar k(const scalar nParticle)
        {
            return cbrt(nParticle);
        }

        //- The factor 1/k^m on the solid stress gradient of a parcel that
        //  carries nParticle real particles (Eq. 35, 43)
        scalar factor(const scalar nParticle) const
        {
            const scalar m = exponent();
            return (m == 0) ? 1.0 : pow(nParticle, -m/3.0);
        }

        //- The parcel-volume-weighted mean factor in each cell (1 in cells
        //  without parcels), for packing models that work on the grid
        tmp<scalarField> cellFactor() const;

        //- Print n_p, k, the equivalent diameter k d_p against the cell
        //  size, the largest fill of one parcel phi_1 = n_p V_p/V_cell and
        //  the parcels per occupied cell,
        //  with a warning where the classic method is known to fail
        void report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeScalingModel(CloudType)                                            \
                                                                               \
    typedef Foam::CloudType::scalingCloudType scalingCloudType;                \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::ScalingModel<scalingCloudType>,                                  \
        0                                                                      \
    );                                                                         \
    namespace Foam                                                             \
    {                                                                          \
        defineTemplateRunTimeSelectionTable                                    \
        (                                                                      \
            ScalingModel<scalingCloudType>,                                    \
            dictionary                                                         \
        );                                                                     \
    }


#define makeScalingModelType(SS, CloudType)                                    \
                                                                               \
    typedef Foam::CloudType::scalingCloudType scalingCloudType;                \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::ScalingModels::SS<scalingCloudType>,                             \
        0                                                                      \
    );                                                                         \
                                                                               \
    Foam::ScalingModel<scalingCloudType>::                                     \
        adddictionaryConstructorToTable                                        \
        <Foam::ScalingModels::SS<scalingCloudType>>                            \
            add##SS##CloudType##scalingCloudType##ConstructorToTable_;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ScalingModel.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
