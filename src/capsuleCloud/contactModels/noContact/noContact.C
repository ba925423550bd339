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

#include "noContact.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{
    defineTypeNameAndDebug(noContact, 0);
    addToRunTimeSelectionTable(contactModel, noContact, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactModels::noContact::noContact(const dictionary& dict)
:
    contactModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::contactModels::noContact::addMembraneForces
(
    const UList<pointField>&,
    const UList<scalarField>&,
    UList<vectorField>&,
    scalarList& gap,
    const boolUList&
) const
{
    gap = GREAT;
}


void Foam::contactModels::noContact::addWallForces
(
    const UList<pointField>&,
    const UList<scalarField>&,
    const wallFaces&,
    UList<vectorField>&,
    scalarList& gap
) const
{
    gap = GREAT;
}


// ************************************************************************* //
