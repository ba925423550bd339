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
    Foam::screenedStokeslet

Group
    grpGgemKernels

Description
    The kernels of the General Geometry Ewald-like Method (Hernandez-Ortiz,
    de Pablo & Graham 2007; paper eqs. 3-4) for a fluid of viscosity eta.

    The point force f is split as f delta = f (delta - g) + f g with the
    screening function of eq. (3),

    \f[
        g_\alpha(r) = \frac{\alpha^3}{\pi^{3/2}} e^{-\alpha^2 r^2}
                      \left(\tfrac{5}{2} - \alpha^2 r^2\right),
        \qquad \int g_\alpha\,dV = 1.
    \f]

    The Stokes flow of the force f g_s (s = alpha or xi) is G_s(r).f with

    \f[
        \mathbf{G}_s(\vec{r}) = \frac{1}{8\pi\eta}\left[
            (\mathbf{I} + \hat{r}\hat{r})\frac{\mathrm{erf}(s r)}{r}
          + (\mathbf{I} - \hat{r}\hat{r})\frac{2 s}{\sqrt{\pi}}
            e^{-s^2 r^2}\right],
        \qquad \mathbf{G}_s(0) = \frac{1}{8\pi\eta}\frac{4 s}{\sqrt\pi}
            \mathbf{I},
    \f]

    which tends to the Stokeslet as s goes to infinity.  The singular local
    kernel of eq. (4) is the Stokeslet minus G_alpha; regularised, as in the
    paper, by spreading each force over the width 1/xi (xi > alpha):

    \f[
        \mathbf{G}_l(\vec{r}) = \mathbf{G}_\xi(\vec{r})
            - \mathbf{G}_\alpha(\vec{r}),
    \f]

    finite at r = 0.  The total velocity (local part plus the global part
    solved on the mesh with the forcing f g_alpha) is then the Stokes flow
    of the forces spread over 1/xi: exact Stokeslets beyond a few 1/xi.
    Beyond the cut-off r_c = c/alpha (c = 4 by default) the local kernel is
    below 5e-7 of its near value and is neglected.

    The local velocity of the sums (localVelocity) and the spreading's
    weight g_alpha (screeningWithinCutoff) take the two radial functions
    of G_l from cubic tables (radialTablePair, both read together; node
    spacing 1/(512 xi): relative error below 1e-11, unit-tested) instead
    of two erf and two exp per pair, and g_alpha from a table against r^2
    (radialTable; no square root; error below 1e-13 of g(0)); local()
    is the direct evaluation.  The free-space
    velocity of G_xi (regularisedVelocity, addRegularisedPair) does the
    same within xi r < 6.5 and takes the Stokeslet beyond, where
    erf(xi r) = 1 and the exponential term is below 1e-17 of the other in
    double precision; regularised() is the direct evaluation.

    The regularisation's error seen from a point at the distance h of a
    plane layer of uniform force density f (the tangent-plane limit of a
    membrane seen from another surface nearby; docs/coupling.md):

    \f[
        \int_{plane} (\mathbf{G} - \mathbf{G}_\xi)\cdot\vec{f}\,dA
        = \frac{1}{2\eta\xi}\left[\frac{e^{-\xi^2h^2}}{2\sqrt\pi}
          - \xi h\,\mathrm{erfc}(\xi h)\right]
          (\mathbf{I} - \hat{n}\hat{n})\cdot\vec{f}
    \f]

    (planeDefect: 1/(4 sqrt(pi) eta xi) on the layer, the own-surface
    correction of correctedRegularisedSum; below 1e-5 of that beyond
    h = 3.5/xi, planeDefectRange).  A normal layer drives no flow.

    Plain numerical kernel: OpenFOAM vector types only, no mesh.

SourceFiles
    screenedStokeslet.C

\*---------------------------------------------------------------------------*/

#ifndef screenedStokeslet_H
#define screenedStokeslet_H

#include "vector.H"
#include "symmTensor.H"
#include "radialTable.H"
#include "radialTablePair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class screenedStokeslet Declaration
\*---------------------------------------------------------------------------*/

class screenedStokeslet
{
    // Private Data

        //- Viscosity
        scalar eta_;

        //- Screening parameter alpha
        scalar alpha_;

        //- Regularisation parameter xi (> alpha)
        scalar xi_;

        //- Cut-off radius
        scalar cutoff_;

        //- 1/(8 pi eta)
        scalar c8_;

        //- Tables of the radial functions of G_l = A I + B r r on
        //  [0, cutoff]: A(r) and B(r) (the coefficient of r r, not rhat
        //  rhat), on the same nodes, read together
        radialTablePair local_;

        //- The same for G_xi on [0, regularisedRange_], the Stokeslet
        //  beyond
        scalar regularisedRange_;
        radialTablePair regularised_;

        //- g_alpha against r^2 on [0, cutoff^2]
        radialTable screeningTable_;


    // Private Member Functions

        //- G_l = A I + B r r at |r|^2 = r2 from the tables; false (and
        //  nothing set) beyond the cut-off
        inline bool localRadial(const scalar r2, scalar& A, scalar& B) const
        {
            if (r2 >= cutoff_*cutoff_)
            {
                return false;
            }
            const scalar mr = std::sqrt(r2);
            local_.evaluate(mr, A, B);
            return true;
        }

        //- G_xi = A I + B r r at |r|^2 = r2: the tables within
        //  regularisedRange_, the Stokeslet beyond
        inline void regularisedRadial(const scalar r2, scalar& A, scalar& B) const
        {
            if (r2 >= regularisedRange_*regularisedRange_)
            {
                const scalar inv = 1/std::sqrt(r2);
                A = c8_*inv;
                B = A*inv*inv;
            }
            else
            {
                const scalar mr = std::sqrt(r2);
                regularised_.evaluate(mr, A, B);
            }
        }

        //- ui += (A I + B r r).fj and uj += (A I + B r r).fi
        static inline void addPair
        (
            const scalar A,
            const scalar B,
            const vector& r,
            const vector& fj,
            const vector& fi,
            vector& ui,
            vector& uj
        )
        {
            ui += A*fj + (B*(r & fj))*r;
            uj += A*fi + (B*(r & fi))*r;
        }


public:

    // Static Member Functions

        //- Radial functions of G_s: G = (A I + B rhat rhat)/(8 pi eta)
        static void radial
        (
            const scalar s,
            const scalar r,
            scalar& A,
            scalar& B
        );

        //- (E - P)/r^2 of G_s, by its series where s r < 1/2 (the
        //  difference cancels there): G_s = (A I + B' r r)/(8 pi eta)
        static scalar radialBOverR2(const scalar s, const scalar r);


    // Constructors

        //- Construct from the viscosity, alpha, xi and the cut-off in units
        //  of 1/alpha
        screenedStokeslet
        (
            const scalar eta,
            const scalar alpha,
            const scalar xi,
            const scalar cutoffFactor = 4
        );


    // Member Functions

        scalar viscosity() const
        {
            return eta_;
        }

        scalar alpha() const
        {
            return alpha_;
        }

        scalar xi() const
        {
            return xi_;
        }

        //- Cut-off radius of the local kernel and of the screening
        scalar cutoff() const
        {
            return cutoff_;
        }

        //- Screening function g_alpha at squared distance r2 (eq. 3)
        scalar screening(const scalar r2) const;

        //- The same from a cubic table, r2 below the squared cut-off (the
        //  spreading's weight: one table lookup instead of an exp)
        inline scalar screeningWithinCutoff(const scalar r2) const
        {
            return screeningTable_(r2);
        }

        //- The tables of G_l's A and B (for loops that evaluate them
        //  themselves: localPairSum), over [0, cutoff]
        const radialTablePair& localTable() const
        {
            return local_;
        }

        //- The table of g_alpha against r^2, on [0, cutoff^2]
        const radialTable& screeningTable() const
        {
            return screeningTable_;
        }

        //- Regularised local kernel G_xi - G_alpha at r
        symmTensor local(const vector& r) const;

        //- Local velocity G_l(r).f (zero beyond the cut-off)
        inline vector localVelocity(const vector& r, const vector& f) const
        {
            scalar A, B;
            if (!localRadial(magSqr(r), A, B))
            {
                return Zero;
            }
            return A*f + (B*(r & f))*r;
        }

        //- Both halves of a pair at once (G_l is even): ui += G_l(r).fj
        //  and uj += G_l(r).fi, one table lookup for the two
        inline void addLocalPair
        (
            const vector& r,
            const scalar r2,
            const vector& fj,
            const vector& fi,
            vector& ui,
            vector& uj
        ) const
        {
            scalar A, B;
            if (localRadial(r2, A, B))
            {
                addPair(A, B, r, fj, fi, ui, uj);
            }
        }

        //- G_alpha: the flow of the global forcing f g_alpha, at r
        symmTensor global(const vector& r) const;

        //- G_xi: the total (regularised) flow, at r
        symmTensor regularised(const vector& r) const;

        //- G_xi(r).f, no cut-off (the free-space flow of a regularised
        //  force), tabulated
        vector regularisedVelocity(const vector& r, const vector& f) const;

        //- Both halves of a pair of G_xi at once: ui += G_xi(r).fj and
        //  uj += G_xi(r).fi
        inline void addRegularisedPair
        (
            const vector& r,
            const scalar r2,
            const vector& fj,
            const vector& fi,
            vector& ui,
            vector& uj
        ) const
        {
            scalar A, B;
            regularisedRadial(r2, A, B);
            addPair(A, B, r, fj, fi, ui, uj);
        }

        //- The singular Stokeslet (r > 0)
        symmTensor stokeslet(const vector& r) const;

        //- The tangential mobility of the plane layer's regularisation
        //  error at the distance h (above)
        scalar planeDefect(const scalar h) const;

        //- The distance beyond which planeDefect is neglected, 3.5/xi
        scalar planeDefectRange() const
        {
            return 3.5/xi_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
