/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Class
    Foam::contactModels::noContact

Group
    grpCapsuleCloud

Description
    No contact forces (type none, the default): the membranes interact only
    through the flow.

SourceFiles
    noContact.C

\*---------------------------------------------------------------------------*/

#ifndef contactModels_noContact_H
#define contactModels_noContact_H

#include "contactModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{

/*---------------------------------------------------------------------------*\
                          Class noContact Declaration
\*---------------------------------------------------------------------------*/

class noContact
:
    public contactModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the contact dictionary
        explicit noContact(const dictionary& dict);


    //- Destructor
    virtual ~noContact() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual scalar range() const
        {
            return 0;
        }

        virtual void addMembraneForces
        (
            const UList<pointField>& x,
            const UList<scalarField>& w,
            UList<vectorField>& F,
            scalarList& gap,
            const boolUList& targets
        ) const;

        virtual void addWallForces
        (
            const UList<pointField>& x,
            const UList<scalarField>& w,
            const wallFaces& walls,
            UList<vectorField>& F,
            scalarList& gap
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
