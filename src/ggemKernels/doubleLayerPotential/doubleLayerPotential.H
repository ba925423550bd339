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
    Foam::doubleLayerPotential

Group
    grpGgemKernels

Description
    The Stokes double-layer potential of a density q on a closed surface S
    (outward normal n), by the stresslet T of the Stokeslet:

    \f[
        \mathcal{W}[\vec{q}](\vec{x}_0) = \frac{1}{4\pi}\int_S
            q_i(\vec{x})\,T_{ijk}(\vec{x} - \vec{x}_0)\,n_k(\vec{x})\,dA,
        \qquad T_{ijk}(\vec{r}) = -6\,\frac{r_i r_j r_k}{r^5}
    \f]

    (Pozrikidis 1992, eq. 2.3.20).  Its identity for a constant density,
    (1/4 pi) int T.n dA = -2 I inside S, -I on S (principal value) and 0
    outside, gives the quadratures used here: the density at a reference
    point is subtracted, so that

    \f[
        \mathcal{W}[\vec{q}](\vec{x}_0) = c\,\vec{q}_0
          + \frac{1}{4\pi}\int_S (\vec{q} - \vec{q}_0)\cdot\mathbf{T}\cdot\hat{n}\,dA,
        \qquad c = -1 \text{ on } S,\ 0 \text{ outside},
    \f]

    with q_0 the density at x_0 on S (the integrand is then bounded, the
    grid quadrature second order in the point spacing) and at the nearest
    source point outside (the near-singular part removed).  The sum takes
    the identity's integral by the same quadrature, so that a constant
    density is exact whatever the grid.  A rigid-body density q = U + Om x x
    gives -q on S and 0 outside: its integrand vanishes pointwise.

    The density is given at quadrature points x_j with area vectors
    n_j w_j.  offSurface, evaluated at every wall face and at the other
    membranes' points, runs over a copy of the layer by component, its
    loop vectorised (GGEM_PAIR_LOOP_CLONES).  Plain numerical kernel:
    OpenFOAM vector types only, no mesh.

SourceFiles
    doubleLayerPotential.C

\*---------------------------------------------------------------------------*/

#ifndef doubleLayerPotential_H
#define doubleLayerPotential_H

#include "vector.H"
#include "mathematicalConstants.H"
#include "tensor.H"
#include "symmTensor.H"
#include "point.H"
#include "UList.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class doubleLayerPotential Declaration
\*---------------------------------------------------------------------------*/

class doubleLayerPotential
{
    // Private Data

        //- Quadrature points, area vectors n w and density of the layer
        const UList<point>& x_;
        const UList<vector>& nw_;
        const UList<vector>& q_;

        //- The same by component, for the vectorised loop of offSurface:
        //  x, y, z of the points, then of n w, then of q (9 n values);
        //  built at the first offSurface (a layer may serve only
        //  onSurface, or nothing: the own membrane's kept operator)
        mutable std::vector<double> byComponent_;


public:

    // Constructors

        //- Construct from the layer's points, area vectors and density
        //  (held by reference)
        doubleLayerPotential
        (
            const UList<point>& x,
            const UList<vector>& nw,
            const UList<vector>& q
        );


    // Member Functions

        //- (1/4 pi) q_i T_ijk(r) (n w)_k for r = x - x0 (the kernel)
        static vector kernel
        (
            const vector& r,
            const vector& q,
            const vector& nw
        );

        //- The pair's block (1/4 pi) T_ijk(r) (n w)_k, symmetric in ij, for
        //  r = x - x0 (r nonzero): kernel(r, q, nw) = block(r, nw) & q
        static symmTensor block(const vector& r, const vector& nw);

        //- The kernel's constant -6/(4 pi)
        static constexpr scalar c6()
        {
            return -1.5/constant::mathematical::pi;
        }

        //- The scale s of the block, block(r, nw) = s r r, given r2 =
        //  |r|^2 (inline: the kept operator builds a million a step)
        static scalar blockScale
        (
            const vector& r,
            const vector& nw,
            const scalar r2
        )
        {
            return blockScale(r & nw, r2);
        }

        //- The same from r.(n w) and |r|^2 (for loops over components)
        static scalar blockScale(const scalar rDotNw, const scalar r2)
        {
            return c6()*rDotNw/(r2*r2*std::sqrt(r2));
        }

        //- W[q] at a point x0 of the surface whose density there is q0
        //  (principal value)
        vector onSurface(const point& x0, const vector& q0) const;

        //- W[q] at a point x0 outside the surface, the layer moved by
        //  'shift' (a periodic image); the density of the nearest point
        //  subtracted
        vector offSurface(const point& x0, const vector& shift = Zero) const;

        //- The plain quadrature of W[q] at x0, no subtraction (for tests:
        //  the identity's integral, the convergence of the subtraction)
        vector plain(const point& x0) const;

        //- The quadrature of (1/4 pi) int T.n dA at x0 (times a vector q:
        //  q.M), the identity's integral
        tensor identityIntegral(const point& x0) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
