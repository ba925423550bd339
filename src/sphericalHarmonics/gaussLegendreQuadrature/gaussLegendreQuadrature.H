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
    Foam::gaussLegendreQuadrature

Description
    Gauss-Legendre nodes x_i and weights w_i on [-1, 1],

    \f[
        \int_{-1}^{1} f(x)\,dx \approx \sum_{i=0}^{n-1} w_i f(x_i),
    \f]

    exact for polynomials of degree up to 2n - 1.  Nodes are the roots of
    P_n, found by Newton's method from Tricomi's estimate and ordered from
    x = 1 down to x = -1 (colatitude theta = acos(x) increasing, north to
    south); w_i = 2 / ((1 - x_i^2) P_n'(x_i)^2).  Plain C++, no OpenFOAM
    types.

SourceFiles
    gaussLegendreQuadrature.C

\*---------------------------------------------------------------------------*/

#ifndef gaussLegendreQuadrature_H
#define gaussLegendreQuadrature_H

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class gaussLegendreQuadrature Declaration
\*---------------------------------------------------------------------------*/

class gaussLegendreQuadrature
{
    // Private Data

        //- Nodes, descending from 1 to -1
        std::vector<double> x_;

        //- Weights
        std::vector<double> w_;


public:

    // Constructors

        //- Construct the n-point rule (n >= 1)
        explicit gaussLegendreQuadrature(const int n);


    // Member Functions

        //- Number of nodes
        int size() const
        {
            return int(x_.size());
        }

        //- Nodes x_i = cos(theta_i), descending
        const std::vector<double>& nodes() const
        {
            return x_;
        }

        //- Weights
        const std::vector<double>& weights() const
        {
            return w_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
