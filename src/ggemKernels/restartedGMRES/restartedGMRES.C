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

#include "restartedGMRES.H"

#include <cmath>

namespace
{
    double dot(const std::vector<double>& a, const std::vector<double>& b)
    {
        double s = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            s += a[i]*b[i];
        }
        return s;
    }
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::restartedGMRES::restartedGMRES
(
    const double tolerance,
    const int maxIterations,
    const int restart
)
:
    tolerance_(tolerance),
    maxIterations_(maxIterations),
    restart_(restart)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::restartedGMRES::result Foam::restartedGMRES::solve
(
    const operatorType& A,
    const std::vector<double>& b,
    std::vector<double>& x
) const
{
    const std::size_t n = b.size();
    result res;

    const double bNorm = std::sqrt(dot(b, b));
    if (bNorm == 0)
    {
        x.assign(n, 0);
        res.converged = true;
        return res;
    }

    const int m = restart_;
    std::vector<std::vector<double>> V(m + 1, std::vector<double>(n));
    std::vector<std::vector<double>> H(m + 1, std::vector<double>(m, 0));
    std::vector<double> cs(m), sn(m), g(m + 1), w(n);

    while (true)
    {
        // r = b - A x
        A(x, w);
        for (std::size_t i = 0; i < n; ++i)
        {
            V[0][i] = b[i] - w[i];
        }
        const double beta = std::sqrt(dot(V[0], V[0]));
        res.residual = beta/bNorm;
        if (res.residual <= tolerance_)
        {
            res.converged = true;
            return res;
        }
        if (res.iterations >= maxIterations_)
        {
            return res;
        }
        for (double& v : V[0])
        {
            v /= beta;
        }
        std::fill(g.begin(), g.end(), 0);
        g[0] = beta;

        int k = 0;
        for (; k < m && res.iterations < maxIterations_; ++k)
        {
            A(V[k], w);
            ++res.iterations;
            for (int j = 0; j <= k; ++j)
            {
                H[j][k] = dot(w, V[j]);
                for (std::size_t i = 0; i < n; ++i)
                {
                    w[i] -= H[j][k]*V[j][i];
                }
            }
            H[k + 1][k] = std::sqrt(dot(w, w));
            if (H[k + 1][k] > 0)
            {
                for (std::size_t i = 0; i < n; ++i)
                {
                    V[k + 1][i] = w[i]/H[k + 1][k];
                }
            }

            // Apply the earlier rotations, then make this column's
            for (int j = 0; j < k; ++j)
            {
                const double t = cs[j]*H[j][k] + sn[j]*H[j + 1][k];
                H[j + 1][k] = -sn[j]*H[j][k] + cs[j]*H[j + 1][k];
                H[j][k] = t;
            }
            const double d = std::hypot(H[k][k], H[k + 1][k]);
            cs[k] = H[k][k]/d;
            sn[k] = H[k + 1][k]/d;
            H[k][k] = d;
            H[k + 1][k] = 0;
            g[k + 1] = -sn[k]*g[k];
            g[k] = cs[k]*g[k];

            if (std::abs(g[k + 1])/bNorm <= tolerance_)
            {
                ++k;
                break;
            }
        }

        // x += V y, H y = g (upper triangular k x k)
        std::vector<double> y(k);
        for (int j = k - 1; j >= 0; --j)
        {
            double s = g[j];
            for (int l = j + 1; l < k; ++l)
            {
                s -= H[j][l]*y[l];
            }
            y[j] = s/H[j][j];
        }
        for (int j = 0; j < k; ++j)
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                x[i] += y[j]*V[j][i];
            }
        }
    }
}


// ************************************************************************* //
