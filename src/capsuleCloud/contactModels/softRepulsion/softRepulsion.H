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
    Foam::contactModels::softRepulsion

Group
    grpCapsuleCloud

Description
    A smooth short-range repulsion defined by the contact pressure between
    two parallel surfaces at gap h, and between a membrane and a wall:

        \f[
            p(h) = p_0 \left(1 - \frac{h}{\delta}\right)^2, \quad h < \delta,
        \f]

    zero beyond the range delta, p_0 at contact.  Between two membranes it
    acts through equal and opposite point forces between their points i
    and j at distance r,

        \f[
            \vec{F}_{ij} = w_i w_j\, \phi(r)\, \frac{\vec{x}_i - \vec{x}_j}{r},
            \qquad
            \phi(r) = -\frac{1}{2\pi} \frac{d}{dr}\frac{p(r)}{r}
                    = \frac{p_0}{2\pi}\left[\frac{(1 - r/\delta)^2}{r^2}
                    + \frac{2 (1 - r/\delta)}{\delta r}\right],
        \f]

    with the points' area weights w: the kernel whose integral over a plane
    at gap h is p(h) (2 pi h int_h^delta phi dr = p(h)), so that the force
    does not depend on the resolution.  phi grows like 1/r^2 as two points
    meet (r is floored at delta/20).  A wall pushes each membrane point
    within delta of the plane of its nearest face by w_i p(d) along the
    face normal (d the distance to that plane; a point beyond it feels
    p_0).  Momentum is conserved between membranes; the walls take the
    rest.

    The force is stiff near contact: the membranes' time-step estimate does
    not include it; at p_0 of the order of the membrane modulus over the
    range the default step is stable (test capsuleContact).

Usage
    \verbatim
    contact
    {
        type        softRepulsion;
        range       0.1;        // delta [length]
        pressure    0.5;        // p_0 [force/area]
    }
    \endverbatim

SourceFiles
    softRepulsion.C

\*---------------------------------------------------------------------------*/

#ifndef contactModels_softRepulsion_H
#define contactModels_softRepulsion_H

#include "contactModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{

/*---------------------------------------------------------------------------*\
                        Class softRepulsion Declaration
\*---------------------------------------------------------------------------*/

class softRepulsion
:
    public contactModel
{
    // Private Data

        //- Range delta
        scalar range_;

        //- Pressure at contact p_0
        scalar pressure_;


public:

    //- Runtime type information
    TypeName("softRepulsion");


    // Constructors

        //- Construct from the contact dictionary
        explicit softRepulsion(const dictionary& dict);

        //- Construct from the range and the contact pressure
        softRepulsion(const scalar range, const scalar pressure);


    //- Destructor
    virtual ~softRepulsion() = default;


    // Member Functions

        virtual bool active() const
        {
            return true;
        }

        virtual scalar range() const
        {
            return range_;
        }

        //- The contact pressure p(h) between parallel surfaces at gap h
        scalar pressure(const scalar h) const;

        //- The pair kernel phi(r) [force/length^4]
        scalar pairKernel(const scalar r) const;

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
