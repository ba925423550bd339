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
    Foam::localOperators::extrapolatedRegularisedSum

Group
    grpGgemKernels

Description
    The local velocity of a membrane at its own points to fifth order in
    the regularisation width: the sum over its own points is taken with
    the combination of two widths 1/xi and r/xi (r = sqrt 2) whose
    third-order errors cancel (Richardson extrapolation in the width, as in
    Beale & Tlupova's extrapolated regularisation),

    \f[
        \mathbf{G}_c = w_1\mathbf{G}_\xi + w_2\mathbf{G}_{\xi/r},
        \qquad w_2 = -\frac{1}{r^3 - 1},\quad w_1 = 1 - w_2,
    \f]

    plus the analytic first-order term of the combination
    (correctedRegularisedSum, coefficient w_1 + w_2 r = 0.773).  The other
    surfaces' sources keep G_xi: the wider kernel would carry its larger
    error (erfc(xi r/r)) to points off the membrane.  The extra sum over
    the membrane's own points has the kernel w_2 (G_{xi/r} - G_xi), whose
    range is 5 r/xi (erfc 5 = 1.5e-12), tabulated as the local kernel is;
    each pair is evaluated once.  The error left is O(xi^-5), with the
    cost of one pair sum per membrane (the membrane's own images across
    periodic boundaries are farther than the range).

SourceFiles
    extrapolatedRegularisedSum.C

\*---------------------------------------------------------------------------*/

#ifndef extrapolatedRegularisedSum_H
#define extrapolatedRegularisedSum_H

#include "correctedRegularisedSum.H"
#include "radialTablePair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace localOperators
{

/*---------------------------------------------------------------------------*\
                 Class extrapolatedRegularisedSum Declaration
\*---------------------------------------------------------------------------*/

class extrapolatedRegularisedSum
:
    public correctedRegularisedSum
{
    // Private Data

        //- The second width's xi (xi/sqrt 2)
        scalar xi2_;

        //- Weight of G_xi2 (negative)
        scalar w2_;

        //- Range of the difference kernel
        scalar range_;

        //- Radial functions of w2 (G_xi2 - G_xi) = A I + B r r, read
        //  together
        radialTablePair AB_;


public:

    //- Runtime type information
    TypeName("extrapolatedRegularisedSum");


    // Constructors

        //- Construct from the ggem dictionary and the kernels
        extrapolatedRegularisedSum
        (
            const dictionary& dict,
            const screenedStokeslet& kernel
        );


    //- Destructor
    virtual ~extrapolatedRegularisedSum() = default;


    // Member Functions

        virtual label order() const
        {
            return 5;
        }

        //- The second width's xi
        scalar xi2() const
        {
            return xi2_;
        }

        //- The analytic term's and the extra sum's mobility
        virtual scalar correctionMobility(const scalar k) const;

        virtual void correctOwnSurface
        (
            const UList<point>& x,
            const UList<vector>& n,
            const UList<vector>& F,
            const UList<vector>& f,
            UList<vector>& u
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace localOperators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
