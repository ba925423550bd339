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
    Foam::associatedLegendreTable

Description
    Orthonormal associated Legendre functions of the paper's eq. (6),

    \f[
        \bar{P}_n^m(x) = \frac{1}{2^n n!}
        \sqrt{\frac{(2n+1)(n-m)!}{2(n+m)!}}\,(1-x^2)^{m/2}
        \frac{d^{n+m}}{dx^{n+m}}(x^2-1)^n,
        \qquad \int_{-1}^{1} \bar{P}_n^m \bar{P}_{n'}^m\,dx = \delta_{nn'},
    \f]

    (no Condon-Shortley phase), and their first and second derivatives in
    the colatitude theta (x = cos theta), tabulated for 0 <= m <= n < L at
    given nodes.  Computed without factorials by the stable recurrences

    \f[
        \bar{P}_0^0 = 1/\sqrt{2},\quad
        \bar{P}_m^m = \sqrt{\tfrac{2m+1}{2m}}\sin\theta\,\bar{P}_{m-1}^{m-1},
        \quad
        \bar{P}_n^m = a_{nm}\left(x\bar{P}_{n-1}^m
            - b_{nm}\bar{P}_{n-2}^m\right),
    \f]
    with \f$a_{nm} = \sqrt{(4n^2-1)/(n^2-m^2)}\f$ and
    \f$b_{nm} = \sqrt{((n-1)^2-m^2)/(4(n-1)^2-1)}\f$; then
    \f$\sin\theta\,\partial_\theta\bar{P}_n^m = n x \bar{P}_n^m
      - \sqrt{(n^2-m^2)(2n+1)/(2n-1)}\,\bar{P}_{n-1}^m\f$ and, from
    Legendre's equation,
    \f$\partial^2_\theta\bar{P}_n^m = -\cot\theta\,\partial_\theta\bar{P}_n^m
      + (m^2/\sin^2\theta - n(n+1))\bar{P}_n^m\f$.
    The derivative formulas divide by sin(theta): nodes must not be poles.

    Layout: for each m a column-major matrix of nNodes rows and L - m
    columns (column k is degree n = m + k), as used by the transform.

SourceFiles
    associatedLegendreTable.C

\*---------------------------------------------------------------------------*/

#ifndef associatedLegendreTable_H
#define associatedLegendreTable_H

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class associatedLegendreTable Declaration
\*---------------------------------------------------------------------------*/

class associatedLegendreTable
{
    // Private Data

        //- Degrees 0 .. L-1
        int L_;

        //- Number of nodes
        int nNodes_;

        //- Per order m: values, d/dtheta, d2/dtheta2 (nNodes x (L-m))
        std::vector<std::vector<double>> P_, dP_, d2P_;


public:

    // Constructors

        //- Tabulate degrees < L at the nodes x_i = cos(theta_i), |x_i| < 1
        associatedLegendreTable(const int L, const std::vector<double>& x);


    // Member Functions

        //- Degree bound L
        int L() const
        {
            return L_;
        }

        //- Number of nodes
        int nNodes() const
        {
            return nNodes_;
        }

        //- Values of order m: column-major nNodes x (L - m)
        const double* P(const int m) const
        {
            return P_[m].data();
        }

        //- d/dtheta of order m
        const double* dP(const int m) const
        {
            return dP_[m].data();
        }

        //- d2/dtheta2 of order m
        const double* d2P(const int m) const
        {
            return d2P_[m].data();
        }

        //- P_n^m(x) for one x (any x in [-1, 1], poles included)
        static double value(const int n, const int m, const double x);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
