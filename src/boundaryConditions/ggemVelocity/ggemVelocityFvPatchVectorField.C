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

#include "ggemVelocityFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "capsuleCloud.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ggemVelocityFvPatchVectorField::ggemVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(p, iF),
    uWall_()
{}


Foam::ggemVelocityFvPatchVectorField::ggemVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    fixedValueFvPatchVectorField(p, iF, dict, false),
    uWall_(PatchFunction1<vector>::New(p.patch(), "uWall", dict))
{
    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        fvPatchVectorField::operator=(uWall());
    }
}


Foam::ggemVelocityFvPatchVectorField::ggemVelocityFvPatchVectorField
(
    const ggemVelocityFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchVectorField(ptf, p, iF, mapper),
    uWall_(ptf.uWall_.clone(p.patch()))
{
    uWall_().autoMap(mapper);
}


Foam::ggemVelocityFvPatchVectorField::ggemVelocityFvPatchVectorField
(
    const ggemVelocityFvPatchVectorField& ptf
)
:
    fixedValueFvPatchVectorField(ptf),
    uWall_(ptf.uWall_.clone(this->patch().patch()))
{}


Foam::ggemVelocityFvPatchVectorField::ggemVelocityFvPatchVectorField
(
    const ggemVelocityFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(ptf, iF),
    uWall_(ptf.uWall_.clone(this->patch().patch()))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField>
Foam::ggemVelocityFvPatchVectorField::uWall() const
{
    return uWall_->value(this->db().time().timeOutputValue());
}


void Foam::ggemVelocityFvPatchVectorField::autoMap
(
    const fvPatchFieldMapper& m
)
{
    fixedValueFvPatchVectorField::autoMap(m);
    uWall_().autoMap(m);
}


void Foam::ggemVelocityFvPatchVectorField::rmap
(
    const fvPatchVectorField& ptf,
    const labelList& addr
)
{
    fixedValueFvPatchVectorField::rmap(ptf, addr);

    const ggemVelocityFvPatchVectorField& tiptf =
        refCast<const ggemVelocityFvPatchVectorField>(ptf);

    uWall_().rmap(tiptf.uWall_(), addr);
}


void Foam::ggemVelocityFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const capsuleCloud* cloud = capsuleCloud::find(this->db());
    if (cloud)
    {
        operator==(uWall() - cloud->coupling().wallCorrection(patch()));
    }
    else
    {
        operator==(uWall());
    }

    fixedValueFvPatchVectorField::updateCoeffs();
}


void Foam::ggemVelocityFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    uWall_->writeData(os);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        ggemVelocityFvPatchVectorField
    );
}

// ************************************************************************* //
