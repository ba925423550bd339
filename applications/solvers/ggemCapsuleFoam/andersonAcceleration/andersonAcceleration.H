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
    Foam::andersonAcceleration

Description
    Anderson acceleration (Walker & Ni 2011, "type II") of a fixed-point
    iteration x -> G(x), here one SIMPLEC iteration of the global Stokes
    problem acting on the state (U, p).  With f_k = G(x_k) - x_k and the
    differences DF, DG of the last m residuals and images,

    \f[
        \gamma = \arg\min_\gamma \| f_k - \Delta F\,\gamma \|,
        \qquad x_{k+1} = G(x_k) - \Delta G\,\gamma,
    \f]

    which for a linear iteration (as SIMPLEC is on a Stokes problem) is
    equivalent to GMRES on its residual: the slowly converging smooth modes
    of SIMPLEC (contraction about 0.87 per iteration on the L-bend) are
    removed in a few iterations.  The norm weights the cells by their
    volume and the pressure by (U_ref/p_ref)^2 so that both fields count.
    The small least-squares problem is solved by its regularised normal
    equations (m <= 10).

SourceFiles
    andersonAcceleration.C

\*---------------------------------------------------------------------------*/

#ifndef andersonAcceleration_H
#define andersonAcceleration_H

#include "volFields.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class andersonAcceleration Declaration
\*---------------------------------------------------------------------------*/

class andersonAcceleration
{
    // Private Data

        //- Depth (number of residual differences kept)
        label depth_;

        //- The last residual f and image g (internal fields, U then p)
        autoPtr<vectorField> fU_, gU_;
        autoPtr<scalarField> fp_, gp_;

        //- Differences of residuals and images, newest last
        PtrList<vectorField> dFU_, dGU_;
        PtrList<scalarField> dFp_, dGp_;

        //- Weight of the pressure in the norm
        scalar pWeight_;

        //- Cell volumes
        const scalarField& V_;


    // Private Member Functions

        //- Weighted inner product of two states
        scalar dot
        (
            const vectorField& aU,
            const scalarField& ap,
            const vectorField& bU,
            const scalarField& bp
        ) const;


public:

    // Constructors

        //- Construct with the depth for a mesh
        andersonAcceleration(const label depth, const fvMesh& mesh);


    // Member Functions

        //- Forget the history (start of a solve)
        void reset();

        //- Given the input x = (U0, p0) of an iteration and its output
        //  g = (U, p), replace (U, p) by the accelerated next input
        void update
        (
            const vectorField& U0,
            const scalarField& p0,
            volVectorField& U,
            volScalarField& p
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
