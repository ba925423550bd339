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

#include "capsuleForce.H"
#include "capsuleCloud.H"
#include "fvMatrices.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(capsuleForce, 0);
    addToRunTimeSelectionTable(option, capsuleForce, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::capsuleCloud& Foam::fv::capsuleForce::cloud() const
{
    const capsuleCloud* c = capsuleCloud::find(mesh_);
    if (!c)
    {
        FatalErrorInFunction
            << "fvOption " << name_ << " (capsuleForce) needs the capsules "
            << "of constant/capsuleProperties, created by ggemCapsuleFoam"
            << exit(FatalError);
    }
    return *c;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::capsuleForce::capsuleForce
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(sourceName, modelType, dict, mesh)
{
    fieldNames_ = coeffs_.getOrDefault<wordList>("fields", wordList(1, "U"));
    applied_.setSize(fieldNames_.size(), false);

    // Tell the cloud that its forcing reaches the momentum equation (it
    // refuses to run without)
    const capsuleCloud* c = capsuleCloud::find(mesh_);
    if (c)
    {
        c->coupling().attachForcing(name_);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fv::capsuleForce::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += cloud().coupling().globalForcing();
}


void Foam::fv::capsuleForce::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += rho*cloud().coupling().globalForcing();
}


bool Foam::fv::capsuleForce::read(const dictionary& dict)
{
    return option::read(dict);
}


// ************************************************************************* //
