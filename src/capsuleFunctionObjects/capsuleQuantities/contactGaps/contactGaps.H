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
    Foam::capsuleQuantities::contactGaps

Group
    grpCapsuleFunctionObjects

Description
    The capsule's smallest gaps at the last force evaluation: to another
    membrane's points and to the plane of the nearest wall face, from the
    contact model (columns gapCapsule gapWall; -1 beyond twice the contact
    range, or without contact).

SourceFiles
    contactGaps.C

\*---------------------------------------------------------------------------*/

#ifndef capsuleQuantities_contactGaps_H
#define capsuleQuantities_contactGaps_H

#include "capsuleQuantity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace capsuleQuantities
{

/*---------------------------------------------------------------------------*\
                         Class contactGaps Declaration
\*---------------------------------------------------------------------------*/

class contactGaps
:
    public capsuleQuantity
{
public:

    //- Runtime type information
    TypeName("contactGaps");


    // Constructors

        //- Construct from the function object's dictionary
        explicit contactGaps(const dictionary& dict);


    //- Destructor
    virtual ~contactGaps() = default;


    // Member Functions

        virtual wordList columns() const;

        virtual void values
        (
            const capsuleCloud& cloud,
            const capsule& c,
            DynamicList<scalar>& row
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace capsuleQuantities
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
