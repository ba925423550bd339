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
    Foam::screenedForcing

Group
    grpGgemKernels

Description
    The global part's forcing (the paper's eq. 3): the point forces f_i at
    x_i spread by the screening function g_alpha of screenedStokeslet,

    \f[
        \vec{\rho}_g(\vec{x}) = \sum_{|\vec{x} - \vec{x}_i| < r_c}
            \vec{f}_i\, g_\alpha(|\vec{x} - \vec{x}_i|),
        \qquad g_\alpha(r) = \frac{\alpha^3}{\pi^{3/2}}
            e^{-\alpha^2 r^2}\left(\frac{5}{2} - \alpha^2 r^2\right),
    \f]

    evaluated at a point (a cell centre) as a sum over the sources in the
    bins around it (pointBins, bins of at least half the cut-off r_c).  Each
    evaluation gathers instead of scattering: the sources are kept by
    component in bin order, so that each run of bins is one loop, the
    distance test a mask and g_alpha the kernel's cubic table, vectorised
    (GGEM_PAIR_LOOP_CLONES).  Spreading source by source onto the cells
    instead scatters into the cells, a loop that stays scalar.  The sum's
    terms are those of that scatter, in another order.  Plain numerical
    kernel: no mesh.

SourceFiles
    screenedForcing.C

\*---------------------------------------------------------------------------*/

#ifndef screenedForcing_H
#define screenedForcing_H

#include "screenedStokeslet.H"
#include "pointBins.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class screenedForcing Declaration
\*---------------------------------------------------------------------------*/

class screenedForcing
{
    // Private Data

        const screenedStokeslet& G_;

        const pointBins& bins_;

        //- The sources and their forces in bin order, by component: x, y,
        //  z of the points, then of the forces (6 n values)
        std::vector<double> byComponent_;

        //- The sources' box grown by the cut-off: no forcing outside
        boundBox reach_;


public:

    // Constructors

        //- Construct from the kernel, the sources' bins and their forces
        //  (by the sources' original index; all held by reference but the
        //  forces, copied in bin order)
        screenedForcing
        (
            const screenedStokeslet& G,
            const pointBins& bins,
            const UList<vector>& forces
        );


    // Member Functions

        //- rho_g at x
        vector operator()(const point& x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
