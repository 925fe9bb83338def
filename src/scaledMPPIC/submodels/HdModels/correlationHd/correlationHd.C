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

#include "correlationHd.H"
#include "addToRunTimeSelectionTable.H"
#include <limits>

namespace Foam
{
namespace HdModels
{
    defineTypeNameAndDebug(correlationHd, 0);
    addToRunTimeSelectionTable(HdModel, correlationHd, dictionary);
}
}

const Foam::Enum<Foam::HdModels::correlationHd::ReynoldsNumber>
Foam::HdModels::correlationHd::ReynoldsNumberNames
({
    { ReynoldsNumber::particle, "particle" },
    { ReynoldsNumber::superficial, "superficial" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::HdModels::correlationHd::correlationHd(const dictionary& dict)
:
    HdModel(),
    Re_(ReynoldsNumberNames.get("ReynoldsNumber", dict)),
    ranges_()
{
    const dictionary& rangesDict = dict.subDict("ranges");
    ranges_.setSize(rangesDict.size());

    label n = 0;
    for (const entry& e : rangesDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(rangesDict)
                << "Entry " << e.keyword() << " of " << rangesDict.name()
                << " is not a range dictionary { voidage (lo hi); a ...;"
                << " b ...; c ...; }" << exit(FatalIOError);
        }
        const dictionary& rd = e.dict();

        const Pair<scalar> v(rd.get<Pair<scalar>>("voidage"));
        if (!(v.first() >= 0 && v.first() < v.second() && v.second() <= 1))
        {
            FatalIOErrorInFunction(rd)
                << "voidage (" << v.first() << ' ' << v.second() << ") in "
                << rd.name() << nl
                << "    A range lo < eps_g <= hi must lie in (0, 1] with"
                << " lo < hi." << exit(FatalIOError);
        }

        range& r = ranges_[n++];
        r.lo = v.first();
        r.hi = v.second();
        r.a = Function1<scalar>::New("a", rd);
        r.b = Function1<scalar>::New("b", rd);
        r.c = Function1<scalar>::New("c", rd);
    }

    if (ranges_.empty())
    {
        FatalIOErrorInFunction(rangesDict)
            << "No voidage range in " << rangesDict.name()
            << exit(FatalIOError);
    }

    // In order of voidage, without overlaps
    for (label i = 0; i < ranges_.size(); ++i)
    {
        for (label j = i + 1; j < ranges_.size(); ++j)
        {
            if (ranges_[j].lo < ranges_[i].lo)
            {
                std::swap(ranges_[i], ranges_[j]);
            }
        }
    }
    for (label i = 1; i < ranges_.size(); ++i)
    {
        if (ranges_[i].lo < ranges_[i-1].hi)
        {
            FatalIOErrorInFunction(rangesDict)
                << "Voidage ranges (" << ranges_[i-1].lo << ' '
                << ranges_[i-1].hi << ") and (" << ranges_[i].lo << ' '
                << ranges_[i].hi << ") overlap in " << rangesDict.name()
                << exit(FatalIOError);
        }
    }

    for (const range& r : ranges_)
    {
        // the range is open at lo: check from just above it
        checkPositive(rangesDict, r.lo + 1e-9*max(r.hi - r.lo, SMALL), r.hi);
    }
}


Foam::HdModels::correlationHd::correlationHd(const correlationHd& m)
:
    HdModel(m),
    Re_(m.Re_),
    ranges_(m.ranges_.size())
{
    forAll(ranges_, i)
    {
        ranges_[i].lo = m.ranges_[i].lo;
        ranges_[i].hi = m.ranges_[i].hi;
        ranges_[i].a.reset(m.ranges_[i].a->clone().ptr());
        ranges_[i].b.reset(m.ranges_[i].b->clone().ptr());
        ranges_[i].c.reset(m.ranges_[i].c->clone().ptr());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar
Foam::HdModels::correlationHd::Hd(const scalar alphac, const scalar Re) const
{
    for (const range& r : ranges_)
    {
        if (alphac > r.lo && alphac <= r.hi)
        {
            const scalar ReH =
                (Re_ == ReynoldsNumber::superficial) ? alphac*Re : Re;

            const scalar base = ReH + r.b->value(alphac);

            // No H_d here: say so with a quiet NaN (which the check when
            // read reports) rather than let pow trap a floating-point error
            if (base <= 0)
            {
                return std::numeric_limits<scalar>::quiet_NaN();
            }

            return r.a->value(alphac)*pow(base, r.c->value(alphac));
        }
    }
    return 1;
}


// ************************************************************************* //
