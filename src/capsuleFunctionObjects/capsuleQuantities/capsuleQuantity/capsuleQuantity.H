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
    Foam::capsuleQuantity

Group
    grpCapsuleFunctionObjects

Description
    A quantity derived from the state of one capsule, written as extra
    columns of its time series (capsuleTimeSeries): the place where a new
    per-capsule measure plugs in.  A derived class names its columns and
    appends their values for a capsule; it is selected by name in the
    function object's dictionary:
    \verbatim
    quantities      (stresslet);
    \endverbatim

SourceFiles
    capsuleQuantity.C
    capsuleQuantityNew.C

\*---------------------------------------------------------------------------*/

#ifndef capsuleQuantity_H
#define capsuleQuantity_H

#include "dictionary.H"
#include "DynamicList.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class capsuleCloud;
class capsule;

/*---------------------------------------------------------------------------*\
                       Class capsuleQuantity Declaration
\*---------------------------------------------------------------------------*/

class capsuleQuantity
{
public:

    //- Runtime type information
    TypeName("capsuleQuantity");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            capsuleQuantity,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the function object's dictionary
        explicit capsuleQuantity(const dictionary&)
        {}


    // Selectors

        //- The quantity of a type, with the function object's dictionary
        static autoPtr<capsuleQuantity> New
        (
            const word& quantityType,
            const dictionary& dict
        );


    //- Destructor
    virtual ~capsuleQuantity() = default;


    // Member Functions

        //- Names of its columns
        virtual wordList columns() const = 0;

        //- Append its values (one per column) for a capsule of the cloud
        virtual void values
        (
            const capsuleCloud& cloud,
            const capsule& c,
            DynamicList<scalar>& row
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
