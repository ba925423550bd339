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
    Foam::contactModel

Group
    grpCapsuleCloud

Description
    Short-range forces that keep membranes apart and off the walls: the
    point forces they add to the membranes (paper step 4, before the
    global forcing), equal and opposite between two membranes, and the
    smallest gaps, per capsule, to another membrane and to a wall.

    Plain numerical kernel: the membranes as points with area weights, the
    walls as faces (centres, unit normals into the fluid, areas); no mesh.

    Selected in constant/capsuleProperties (default none):
    \verbatim
    contact
    {
        type        softRepulsion;  // none | softRepulsion
        range       0.1;            // [length]
        pressure    1;              // [force/area] (softRepulsion)
    }
    \endverbatim

SourceFiles
    contactModel.C
    contactModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef contactModel_H
#define contactModel_H

#include "dictionary.H"
#include "pointField.H"
#include "scalarField.H"
#include "vectorField.H"
#include "boolList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class contactModel Declaration
\*---------------------------------------------------------------------------*/

class contactModel
{
public:

    //- Wall faces: centres, unit normals into the fluid, areas
    struct wallFaces
    {
        pointField centres;
        vectorField normals;
        scalarField areas;
    };


public:

    //- Runtime type information
    TypeName("contactModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            contactModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the contact dictionary (each model reads its
        //  own coefficients)
        explicit contactModel(const dictionary&)
        {}


    // Selectors

        //- The model of the 'contact' sub-dictionary (none without one)
        static autoPtr<contactModel> New(const dictionary& cloudDict);


    //- Destructor
    virtual ~contactModel() = default;


    // Member Functions

        //- Whether the model adds forces at all
        virtual bool active() const = 0;

        //- The distance beyond which no force acts
        virtual scalar range() const = 0;

        //- Add the forces between membranes to F (one field per membrane,
        //  at its points x with area weights w); gap: each membrane's
        //  smallest distance to another membrane's points (GREAT beyond
        //  twice the range).  Only on the membranes a with targets[a]
        //  (empty: all), from all: the others' F is left and their gap
        //  GREAT (each rank its own capsules; periodic images as sources)
        virtual void addMembraneForces
        (
            const UList<pointField>& x,
            const UList<scalarField>& w,
            UList<vectorField>& F,
            scalarList& gap,
            const boolUList& targets
        ) const = 0;

        //- Add the forces of the walls on the membranes to F; gap: each
        //  membrane's smallest distance to a wall face's plane (GREAT
        //  beyond twice the range).  The faces are all the walls' (in
        //  parallel every processor's: a law may take a point's nearest
        //  face only); the points may be a subset (empty lists: no work)
        virtual void addWallForces
        (
            const UList<pointField>& x,
            const UList<scalarField>& w,
            const wallFaces& walls,
            UList<vectorField>& F,
            scalarList& gap
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
