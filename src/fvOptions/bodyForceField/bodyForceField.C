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

#include "bodyForceField.H"
#include "fvMatrices.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(bodyForceField, 0);
    addToRunTimeSelectionTable(option, bodyForceField, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::fv::bodyForceField::readCoeffs()
{
    fieldNames_ = coeffs_.getOrDefault<wordList>("fields", wordList(1, "U"));
    if (fieldNames_.size() != 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "fields: one velocity field expected, got " << fieldNames_
            << exit(FatalIOError);
    }
    applied_.setSize(fieldNames_.size(), false);

    const word forceName(coeffs_.getOrDefault<word>("field", "F"));

    force_.reset
    (
        new volVectorField
        (
            IOobject
            (
                forceName,
                mesh_.time().timeName(),
                mesh_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            ),
            mesh_
        )
    );

    if (force_->dimensions() != dimAcceleration)
    {
        FatalErrorInFunction
            << "field " << force_->objectPath() << " has dimensions "
            << force_->dimensions() << ", expected force per unit mass "
            << dimAcceleration << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::bodyForceField::bodyForceField
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(sourceName, modelType, dict, mesh),
    force_()
{
    readCoeffs();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fv::bodyForceField::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += force_();
}


void Foam::fv::bodyForceField::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += rho*force_();
}


bool Foam::fv::bodyForceField::read(const dictionary& dict)
{
    if (option::read(dict))
    {
        readCoeffs();
        return true;
    }

    return false;
}


// ************************************************************************* //
