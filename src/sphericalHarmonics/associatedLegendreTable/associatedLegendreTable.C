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

#include "associatedLegendreTable.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::associatedLegendreTable::associatedLegendreTable
(
    const int L,
    const std::vector<double>& x
)
:
    L_(L),
    nNodes_(int(x.size())),
    P_(L),
    dP_(L),
    d2P_(L)
{
    if (L < 1)
    {
        throw std::invalid_argument("associatedLegendreTable: L must be >= 1");
    }

    const int n = nNodes_;

    for (int m = 0; m < L; ++m)
    {
        P_[m].assign(size_t(n)*(L - m), 0.0);
        dP_[m].assign(size_t(n)*(L - m), 0.0);
        d2P_[m].assign(size_t(n)*(L - m), 0.0);
    }

    for (int i = 0; i < n; ++i)
    {
        const double c = x[i];
        const double s = std::sqrt((1 - c)*(1 + c));
        if (s <= 0)
        {
            throw std::invalid_argument("associatedLegendreTable: node at a pole");
        }

        double Pmm = 1/std::sqrt(2.0);      // P_m^m, updated along m
        for (int m = 0; m < L; ++m)
        {
            if (m > 0)
            {
                Pmm *= std::sqrt((2.0*m + 1)/(2.0*m))*s;
            }

            double* P = &P_[m][0];
            double* dP = &dP_[m][0];
            double* d2P = &d2P_[m][0];

            // Column k = n - m, row i
            double pnm2 = 0;
            double pnm1 = Pmm;
            P[i] = Pmm;
            for (int deg = m + 1; deg < L; ++deg)
            {
                const double a =
                    std::sqrt((4.0*deg*deg - 1)/(double(deg)*deg - double(m)*m));
                const double b =
                    std::sqrt
                    (
                        (double(deg - 1)*(deg - 1) - double(m)*m)
                       /(4.0*(deg - 1)*(deg - 1) - 1)
                    );
                const double p = a*(c*pnm1 - b*pnm2);
                P[size_t(deg - m)*n + i] = p;
                pnm2 = pnm1;
                pnm1 = p;
            }

            for (int deg = m; deg < L; ++deg)
            {
                const size_t k = size_t(deg - m)*n + i;
                const double Pn = P[k];
                const double Pn1 = (deg > m ? P[k - n] : 0.0);
                const double e =
                    std::sqrt
                    (
                        (double(deg)*deg - double(m)*m)*(2.0*deg + 1)/(2.0*deg - 1)
                    );
                const double dPn = (deg*c*Pn - (deg > m ? e*Pn1 : 0.0))/s;
                dP[k] = dPn;
                d2P[k] = -c/s*dPn + (double(m)*m/(s*s) - double(deg)*(deg + 1))*Pn;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::associatedLegendreTable::value
(
    const int n,
    const int m,
    const double x
)
{
    if (m < 0 || m > n)
    {
        return 0;
    }

    const double s = std::sqrt(std::max(0.0, (1 - x)*(1 + x)));

    double Pmm = 1/std::sqrt(2.0);
    for (int k = 1; k <= m; ++k)
    {
        Pmm *= std::sqrt((2.0*k + 1)/(2.0*k))*s;
    }

    double pnm2 = 0;
    double pnm1 = Pmm;
    for (int deg = m + 1; deg <= n; ++deg)
    {
        const double a =
            std::sqrt((4.0*deg*deg - 1)/(double(deg)*deg - double(m)*m));
        const double b =
            std::sqrt
            (
                (double(deg - 1)*(deg - 1) - double(m)*m)
               /(4.0*(deg - 1)*(deg - 1) - 1)
            );
        const double p = a*(x*pnm1 - b*pnm2);
        pnm2 = pnm1;
        pnm1 = p;
    }

    return pnm1;
}


// ************************************************************************* //
