/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "planePoiseuille.H"
#include "polyPatch.H"
#include "Constant.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace PatchFunction1Types
{
    defineTypeNameAndDebug(planePoiseuille, 0);

    typedef PatchFunction1<vector> vectorPatchFunction1;
    addToRunTimeSelectionTable
    (
        vectorPatchFunction1,
        planePoiseuille,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::scalar Foam::PatchFunction1Types::planePoiseuille::faceAverage
(
    const scalar xi0,
    const scalar xi1
)
{
    if (xi1 - xi0 > SMALL)
    {
        // The integral of 6 xi (1 - xi) is 3 xi^2 - 2 xi^3
        auto F = [](const scalar x) { return x*x*(3 - 2*x); };
        return (F(xi1) - F(xi0))/(xi1 - xi0);
    }

    const scalar xi = 0.5*(xi0 + xi1);
    return 6*xi*(1 - xi);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::PatchFunction1Types::planePoiseuille::readCoeffs
(
    const dictionary& dict
)
{
    meanVelocity_ = Function1<scalar>::New("meanVelocity", dict);

    widthDirection_ = dict.get<vector>("widthDirection");
    if (mag(widthDirection_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "widthDirection must be a non-zero vector, got "
            << widthDirection_ << exit(FatalIOError);
    }
    widthDirection_.normalise();

    flowDirection_ = dict.getOrDefault<vector>("flowDirection", Zero);
    if (mag(flowDirection_) > SMALL)
    {
        flowDirection_.normalise();
        if (mag(flowDirection_ & widthDirection_) > 1e-6)
        {
            FatalIOErrorInFunction(dict)
                << "flowDirection " << flowDirection_
                << " must be normal to widthDirection " << widthDirection_
                << exit(FatalIOError);
        }
    }
}


Foam::tmp<Foam::scalarField>
Foam::PatchFunction1Types::planePoiseuille::shape() const
{
    const polyPatch& pp = this->patch_;

    // Extent of the whole patch across the slit, over all processors
    scalar lo = GREAT;
    scalar hi = -GREAT;
    for (const point& p : pp.localPoints())
    {
        const scalar s = p & widthDirection_;
        lo = min(lo, s);
        hi = max(hi, s);
    }
    reduce(lo, minOp<scalar>());
    reduce(hi, maxOp<scalar>());

    const scalar width = hi - lo;
    if (width < VSMALL)
    {
        FatalErrorInFunction
            << "patch " << pp.name() << " has no extent along widthDirection "
            << widthDirection_ << exit(FatalError);
    }

    // The face average of 6 xi (1 - xi) over the face's extent [xi0, xi1]
    // across the slit, so that the flow rate is exactly Ubar*width*span on
    // a mesh of rectangular faces (the face-centre value overestimates it
    // by (h/w)^2/12)
    const pointField& points = pp.localPoints();
    const faceList& faces = pp.localFaces();

    tmp<scalarField> tshape(new scalarField(pp.size()));
    scalarField& shape = tshape.ref();

    forAll(faces, facei)
    {
        scalar xi0 = GREAT;
        scalar xi1 = -GREAT;
        for (const label pointi : faces[facei])
        {
            const scalar xi = ((points[pointi] & widthDirection_) - lo)/width;
            xi0 = min(xi0, xi);
            xi1 = max(xi1, xi);
        }

        shape[facei] = faceAverage(xi0, xi1);
    }

    return tshape;
}


Foam::tmp<Foam::vectorField>
Foam::PatchFunction1Types::planePoiseuille::direction() const
{
    if (mag(flowDirection_) > SMALL)
    {
        return tmp<vectorField>::New(this->patch_.size(), flowDirection_);
    }

    return -this->patch_.faceNormals();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::PatchFunction1Types::planePoiseuille::planePoiseuille
(
    const polyPatch& pp,
    const word& type,
    const word& entryName,
    const dictionary& dict,
    const bool faceValues
)
:
    PatchFunction1<vector>(pp, entryName, dict, faceValues),
    meanVelocity_(),
    widthDirection_(Zero),
    flowDirection_(Zero)
{
    if (!faceValues)
    {
        FatalIOErrorInFunction(dict)
            << "planePoiseuille gives face values only" << exit(FatalIOError);
    }
    readCoeffs(dict);
}


Foam::PatchFunction1Types::planePoiseuille::planePoiseuille
(
    const planePoiseuille& rhs
)
:
    PatchFunction1<vector>(rhs),
    meanVelocity_(rhs.meanVelocity_.clone()),
    widthDirection_(rhs.widthDirection_),
    flowDirection_(rhs.flowDirection_)
{}


Foam::PatchFunction1Types::planePoiseuille::planePoiseuille
(
    const planePoiseuille& rhs,
    const polyPatch& pp
)
:
    PatchFunction1<vector>(rhs, pp),
    meanVelocity_(rhs.meanVelocity_.clone()),
    widthDirection_(rhs.widthDirection_),
    flowDirection_(rhs.flowDirection_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField>
Foam::PatchFunction1Types::planePoiseuille::value(const scalar t) const
{
    return meanVelocity_->value(t)*shape()*direction();
}


Foam::tmp<Foam::vectorField>
Foam::PatchFunction1Types::planePoiseuille::integrate
(
    const scalar t1,
    const scalar t2
) const
{
    return meanVelocity_->integrate(t1, t2)*shape()*direction();
}


bool Foam::PatchFunction1Types::planePoiseuille::constant() const
{
    return meanVelocity_->type() == Function1Types::Constant<scalar>::typeName;
}


void Foam::PatchFunction1Types::planePoiseuille::writeData(Ostream& os) const
{
    os.beginBlock(this->name_);
    os.writeEntry("type", typeName);
    meanVelocity_->writeData(os);
    os.writeEntry("widthDirection", widthDirection_);
    if (mag(flowDirection_) > SMALL)
    {
        os.writeEntry("flowDirection", flowDirection_);
    }
    os.endBlock();
}


// ************************************************************************* //
