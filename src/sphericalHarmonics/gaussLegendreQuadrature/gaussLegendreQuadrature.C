/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "gaussLegendreQuadrature.H"

#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gaussLegendreQuadrature::gaussLegendreQuadrature(const int n)
:
    x_(n),
    w_(n)
{
    if (n < 1)
    {
        throw std::invalid_argument("gaussLegendreQuadrature: n must be >= 1");
    }

    const double pi = M_PI;

    // Roots come in +- pairs: find the ones with x > 0 (and x = 0 for odd n)
    for (int i = 0; i < (n + 1)/2; ++i)
    {
        // Tricomi's estimate of the i-th root, descending
        const double theta = pi*(4*i + 3)/(4*n + 2);
        double x =
            (1 - (n - 1.0)/(8.0*n*n*n) - 1/(384.0*n*n*n*n)*(39 - 28/std::pow(std::sin(theta), 2)))
           *std::cos(theta);

        double dP = 1;
        for (int iter = 0; iter < 100; ++iter)
        {
            // P_n(x) and P_n'(x) by the three-term recurrence
            double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k)
            {
                const double p2 = ((2*k - 1)*x*p1 - (k - 1)*p0)/k;
                p0 = p1;
                p1 = p2;
            }
            const double P = (n == 1 ? x : p1);
            const double Pm1 = (n == 1 ? 1 : p0);
            dP = n*(x*P - Pm1)/(x*x - 1);

            const double dx = P/dP;
            x -= dx;
            if (std::abs(dx) < 1e-16)
            {
                break;
            }
        }

        // Recompute P_n' at the converged root for the weight
        double p0 = 1, p1 = x;
        for (int k = 2; k <= n; ++k)
        {
            const double p2 = ((2*k - 1)*x*p1 - (k - 1)*p0)/k;
            p0 = p1;
            p1 = p2;
        }
        dP = (n == 1 ? 1 : n*(x*p1 - p0)/(x*x - 1));

        const double w = 2/((1 - x*x)*dP*dP);

        x_[i] = x;
        w_[i] = w;
        x_[n - 1 - i] = -x;
        w_[n - 1 - i] = w;
    }

    if (n % 2 == 1)
    {
        x_[n/2] = 0;
    }
}


// ************************************************************************* //
