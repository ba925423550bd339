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
    Foam::doubleLayerSelfOperator

Group
    grpGgemKernels

Description
    A surface's double layer at its own points, the principal value of
    doubleLayerPotential::onSurface, with the geometry of every
    (target, source) pair kept:

    \f[
        \mathcal{W}[\vec{q}](\vec{x}_i) = \sum_j \mathbf{K}_{ij}\cdot\vec{q}_j
          - \mathbf{M}_i\cdot\vec{q}_i - \vec{q}_i,
        \qquad \mathbf{K}_{ij} = -\frac{6}{4\pi}
            \frac{(\vec{r}_{ij}\cdot\hat{n}_j w_j)}{r_{ij}^5}\,
            \vec{r}_{ij}\vec{r}_{ij},
        \quad \mathbf{M}_i = \sum_j \mathbf{K}_{ij}
    \f]

    (r_ij = x_j - x_i, K_ij = doubleLayerPotential::block; a coincident pair
    contributes nothing, as there).
    An iterative solve applies the operator many times to one geometry:
    kept, each application is one rank-one block K_ij = s_ij r_ij r_ij per
    pair, (s r (r . q)), instead of the kernel's power and division.  Only
    s is stored, in single precision (4 bytes a pair; the rounding, about
    6e-8 of each term, is below the tolerance of the solves it serves); r
    is the difference of the points, kept in double by component, and the
    sums and M are in double.  The loops over the sources vectorise (omp
    simd): each target's s in turn, the points and the density by
    component.  q_i is
    the density at target i, q_j at the sources (another grid of the same
    surface).  Plain numerical kernel: no mesh.

SourceFiles
    doubleLayerSelfOperator.C

\*---------------------------------------------------------------------------*/

#ifndef doubleLayerSelfOperator_H
#define doubleLayerSelfOperator_H

#include "vector.H"
#include "symmTensor.H"
#include "point.H"
#include "UList.H"
#include "List.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class doubleLayerSelfOperator Declaration
\*---------------------------------------------------------------------------*/

class doubleLayerSelfOperator
{
    // Private Data

        label nTargets_;
        label nSources_;

        //- s_ij of K_ij = s_ij r_ij r_ij, target-major
        std::vector<float> s_;

        //- The targets, and the sources by component (x of all, then y,
        //  then z)
        List<point> targets_;
        std::vector<double> sources_;

        //- M_i
        List<symmTensor> M_;


    // Private Member Functions

        //- The sources' density by component (x of all, then y, then z)
        void byComponent
        (
            const UList<vector>& q,
            std::vector<double>& qc
        ) const;

        //- W[q] at target i, the density by component
        vector apply(const label i, const double* qc, const vector& q0) const;


public:

    // Constructors

        //- Construct empty (nothing kept)
        doubleLayerSelfOperator();

        //- Construct from the targets (points of the surface) and the
        //  sources' points and area vectors n w
        doubleLayerSelfOperator
        (
            const UList<point>& targets,
            const UList<point>& sources,
            const UList<vector>& nw
        );


    // Member Functions

        //- Bytes the pairs take for nTargets x nSources
        static double bytes(const label nTargets, const label nSources)
        {
            return 4.0*double(nTargets)*double(nSources);
        }

        //- Keep another geometry, reusing the storage (a solve per step
        //  on a moving membrane)
        void update
        (
            const UList<point>& targets,
            const UList<point>& sources,
            const UList<vector>& nw
        );

        //- Whether it holds an operator
        bool valid() const
        {
            return nTargets_ > 0;
        }

        //- W[q] at target i, q the sources' density, q0 the target's
        vector apply
        (
            const label i,
            const UList<vector>& q,
            const vector& q0
        ) const;

        //- v_i += c W[q](x_i) at every target, q0 the targets' density
        //  (one reordering of q for all targets)
        void addApplied
        (
            const UList<vector>& q,
            const UList<vector>& q0,
            const scalar c,
            UList<vector>& v
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
