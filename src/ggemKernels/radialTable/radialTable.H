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
    Foam::radialTable

Group
    grpGgemKernels

Description
    A smooth even function f(r) on [0, r_max], tabulated at r_i = i h and
    evaluated by the cubic Lagrange interpolant through the four nodes
    around r:

    \f[
        f(r) \approx \sum_{k=-1}^{2} f(r_{i+k})\, L_k(t),
        \qquad r = (i + t) h,\ 0 \le t < 1,
    \f]

    with L_k the cubic Lagrange basis on the nodes -1, 0, 1, 2.  The error
    is about h^4 max|f''''|/24; the node below r = 0 is f(h) (f is even),
    or f(-h) for a function tabulated against r^2 (smooth through 0).

    Used for the radial functions of the GGEM local kernel in place of two
    erf and two exp per pair (screenedStokeslet): the local sum's cost per
    pair fell from about 42 to 34 ns (benchmarks/scaling, N = 32).

    Plain numerical kernel: no mesh.

SourceFiles
    radialTableI.H
    radialTableTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef radialTable_H
#define radialTable_H

#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class radialTable Declaration
\*---------------------------------------------------------------------------*/

class radialTable
{
    // Private Data

        //- Number of intervals over [0, rMax]
        label n_;

        //- Node spacing and its inverse
        scalar h_;
        scalar invH_;

        //- f(i h) for i = -1 .. n + 2, stored at i + 1
        scalarList f_;


public:

    // Constructors

        //- Null constructor: an empty table (evaluation not allowed)
        radialTable();

        //- Tabulate the even function f (callable as f(r), r >= 0) on
        //  [0, rMax] with nIntervals intervals.  even = false: f is smooth
        //  through 0 (a function of r^2 tabulated against r^2) and the
        //  node below 0 is f(-h)
        template<class Function>
        radialTable
        (
            const Function& f,
            const scalar rMax,
            const label nIntervals,
            const bool even = true
        );


    // Member Functions

        //- Upper end of the tabulated range
        scalar rMax() const
        {
            return n_*h_;
        }

        //- Number of intervals
        label size() const
        {
            return n_;
        }

        //- Node spacing
        scalar spacing() const
        {
            return h_;
        }

        //- f(i h) for i = -1 .. n + 2 (the node values, stored at i + 1)
        const scalarList& nodes() const
        {
            return f_;
        }

        //- The interpolated value at 0 <= r <= rMax
        inline scalar operator()(const scalar r) const;

        //- The same from the node values f (nodes() of a table of n
        //  intervals, 1/h its inverse spacing): for loops that hold the
        //  table's data themselves, so that they vectorise (a gather)
        static inline scalar interpolate
        (
            const scalar* f,
            const label n,
            const scalar invH,
            const scalar r
        );

        //- The interval i of r (of n, 1/h the inverse spacing; the last
        //  beyond them) and the fraction t of r within it
        static inline label interval
        (
            const scalar r,
            const label n,
            const scalar invH,
            scalar& t
        );

        //- The cubic through y0 .. y3 at the nodes -1, 0, 1, 2, at t
        static inline scalar cubic
        (
            const scalar t,
            const scalar y0,
            const scalar y1,
            const scalar y2,
            const scalar y3
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "radialTableI.H"

#ifdef NoRepository
    #include "radialTableTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
