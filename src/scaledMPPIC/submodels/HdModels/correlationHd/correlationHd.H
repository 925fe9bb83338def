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
    Foam::HdModels::correlationHd

Description
    The heterogeneity index as the EMMS correlation form

        H_d = a(eps_g) (Re_H + b(eps_g))^c(eps_g)      for lo < eps_g <= hi

    over one or more voidage ranges, each with its own a, b and c (OpenFOAM
    Function1s of eps_g, for example polynomials); H_d = 1 outside every
    range. Re_H is the Reynolds number the coefficient set was fitted with,
    an input, not a convention:
      - particle:     Re_H = rho_g |u_g - u_p| d_p/mu_g
      - superficial:  Re_H = eps_g rho_g |u_g - u_p| d_p/mu_g
    Ranges must lie in (0, 1] and must not overlap. H_d must be finite and
    positive in every range (checked when read, 0 <= Re <= 1000).

Usage
    \verbatim
    HdModel
    {
        type            correlation;
        ReynoldsNumber  particle;           // particle | superficial
        ranges
        {
            dilute
            {
                voidage     (0.712 0.976);  // lo < eps_g <= hi
                a           polynomial ((0.72 0) (-1.52 1) (0.06 2) (0.97 3));
                b           polynomial ((25.28 0) (-79.46 1) (83.31 2) (-29.12 3));
                c           polynomial ((0.91 0) (4.52 1) (-11.89 2) (6.76 3));
            }
        }
    }
    \endverbatim

SourceFiles
    correlationHd.C

\*---------------------------------------------------------------------------*/

#ifndef correlationHd_H
#define correlationHd_H

#include "HdModel.H"
#include "Function1.H"
#include "PtrList.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace HdModels
{

class correlationHd
:
    public HdModel
{
public:

    //- Which Reynolds number the coefficients take
    enum class ReynoldsNumber { particle, superficial };

    //- Names of the Reynolds numbers
    static const Enum<ReynoldsNumber> ReynoldsNumberNames;

private:

    //- One voidage range and its coefficients
    struct range
    {
        scalar lo, hi;
        autoPtr<Function1<scalar>> a, b, c;
    };

    //- The Reynolds number of the coefficients
    ReynoldsNumber Re_;

    //- The ranges, in order of voidage
    List<range> ranges_;

public:

    //- Runtime type information
    TypeName("correlation");

    //- Construct from dictionary
    explicit correlationHd(const dictionary& dict);

    //- Construct copy
    correlationHd(const correlationHd& m);

    //- Construct and return a clone
    virtual autoPtr<HdModel> clone() const
    {
        return autoPtr<HdModel>(new correlationHd(*this));
    }

    //- H_d
    virtual scalar Hd(const scalar alphac, const scalar Re) const;
};


} // End namespace HdModels
} // End namespace Foam

#endif

// ************************************************************************* //
