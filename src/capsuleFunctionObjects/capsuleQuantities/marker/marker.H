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
    Foam::capsuleQuantities::marker

Group
    grpCapsuleFunctionObjects

Description
    A material point of the membrane relative to the capsule's centroid:
    the membrane points move with the membrane velocity, so a grid point is
    a material point, and its angle about the centroid in the shear plane
    against time gives the tank-treading frequency (the membrane's rotation
    around the shape) as the inclination gives the shape's own rotation
    (swinging, tumbling).  By default the first point of the grid's middle
    latitude row: the reference shape's equator, the rim of a biconcave
    cell.  Columns mx my mz, in the case's lengths.

Usage
    In the capsuleTimeSeries dictionary:
    \verbatim
    quantities      (marker);
    markerPoint     0;          // optional: the grid point's index
    \endverbatim

SourceFiles
    marker.C

\*---------------------------------------------------------------------------*/

#ifndef capsuleQuantities_marker_H
#define capsuleQuantities_marker_H

#include "capsuleQuantity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace capsuleQuantities
{

/*---------------------------------------------------------------------------*\
                           Class marker Declaration
\*---------------------------------------------------------------------------*/

class marker
:
    public capsuleQuantity
{
    // Private Data

        //- The grid point (-1: the first of the middle latitude row)
        label point_;


public:

    //- Runtime type information
    TypeName("marker");


    // Constructors

        //- Construct from the function object's dictionary
        explicit marker(const dictionary& dict);


    //- Destructor
    virtual ~marker() = default;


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
