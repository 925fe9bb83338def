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
    Foam::SolidsFractionModel

Description
    The solids volume fraction eps_s = 1 - eps_g that the gas equations see,
    from the parcels of the cloud (the theta of MP-PIC, paper Eq. 3-4):
      - cell: each parcel's volume in the cell that holds it (OpenFOAM's
              KinematicCloud::theta(), the default);
      - dual: each parcel's volume deposited through the dual mesh onto the
              cell's points and back (dualDeposition): continuous and
              conservative, so that one parcel crossing a face does not make
              the gas fraction jump.
    The cloud keeps the last result as the registered, unwritten field
    <cloud>:solidsFraction, so that function objects (the divergence guard)
    see the fraction the gas saw without depositing again.

Usage
    In constant/cloudProperties:
    \verbatim
    solution
    {
        solidsFraction  dual;   // cell (default) | dual
    }
    \endverbatim

SourceFiles
    SolidsFractionModel.C

\*---------------------------------------------------------------------------*/

#ifndef SolidsFractionModel_H
#define SolidsFractionModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class SolidsFractionModel Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SolidsFractionModel
{
    // Private data

        //- The cloud
        const CloudType& owner_;


public:

    //- Runtime type information
    TypeName("solidsFraction");

    //- Declare runtime constructor selection table
    declareRunTimeSelectionTable
    (
        autoPtr,
        SolidsFractionModel,
        dictionary,
        (
            const CloudType& owner
        ),
        (owner)
    );


    // Constructors

        //- Construct for the cloud
        explicit SolidsFractionModel(const CloudType& owner)
        :
            owner_(owner)
        {}

        //- No copy construct
        SolidsFractionModel(const SolidsFractionModel&) = delete;

        //- No copy assignment
        void operator=(const SolidsFractionModel&) = delete;


    //- Destructor
    virtual ~SolidsFractionModel() = default;


    //- Selector: solution/solidsFraction of the cloud (default cell)
    static autoPtr<SolidsFractionModel<CloudType>> New
    (
        const CloudType& owner
    );


    // Member Functions

        //- The cloud
        const CloudType& owner() const
        {
            return owner_;
        }

        //- The solids volume fraction of the parcels now
        virtual tmp<volScalarField> solidsFraction() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeSolidsFractionModel(CloudType)                                     \
                                                                               \
    typedef Foam::CloudType::scalingCloudType scalingCloudType;                \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::SolidsFractionModel<scalingCloudType>,                           \
        0                                                                      \
    );                                                                         \
    namespace Foam                                                             \
    {                                                                          \
        defineTemplateRunTimeSelectionTable                                    \
        (                                                                      \
            SolidsFractionModel<scalingCloudType>,                             \
            dictionary                                                         \
        );                                                                     \
    }


#define makeSolidsFractionModelType(SS, CloudType)                             \
                                                                               \
    typedef Foam::CloudType::scalingCloudType scalingCloudType;                \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::SolidsFractionModels::SS<scalingCloudType>,                      \
        0                                                                      \
    );                                                                         \
                                                                               \
    Foam::SolidsFractionModel<scalingCloudType>::                              \
        adddictionaryConstructorToTable                                        \
        <Foam::SolidsFractionModels::SS<scalingCloudType>>                     \
            add##SS##CloudType##scalingCloudType##ConstructorToTable_;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SolidsFractionModel.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
