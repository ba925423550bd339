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

#include "sphericalHarmonicSeries.H"
#include "sphericalHarmonicTransform.H"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

// * * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    // The recurrence factors of associatedLegendreTable for degree < L,
    // per (n, m) at n*L + m: a_nm, b_nm and e_nm of the derivative
    struct recurrence
    {
        int L;
        std::vector<double> a, b, e, mm;
    };

    const recurrence& factors(const int L)
    {
        // The last degree's factors first: a closest-point search calls
        // with one L many times, so it takes no map lookup per call
        static thread_local const recurrence* last = nullptr;
        if (last && last->L == L)
        {
            return *last;
        }
        static std::map<int, recurrence> cache;
        auto it = cache.find(L);
        if (it == cache.end())
        {
            recurrence& r = cache[L];
            r.L = L;
            r.a.assign(L*L, 0);
            r.b.assign(L*L, 0);
            r.e.assign(L*L, 0);
            r.mm.assign(L, 0);
            for (int m = 0; m < L; ++m)
            {
                r.mm[m] =
                    m ? std::sqrt((2.0*m + 1)/(2.0*m)) : 1/std::sqrt(2.0);
                for (int n = m; n < L; ++n)
                {
                    const int k = n*L + m;
                    if (n > m)
                    {
                        r.a[k] = std::sqrt
                        (
                            (4.0*n*n - 1)/(double(n)*n - double(m)*m)
                        );
                        r.b[k] = std::sqrt
                        (
                            (double(n - 1)*(n - 1) - double(m)*m)
                           /(4.0*(n - 1)*(n - 1) - 1)
                        );
                    }
                    r.e[k] = std::sqrt
                    (
                        (double(n)*n - double(m)*m)*(2.0*n + 1)/(2.0*n - 1)
                    );
                }
            }
            it = cache.find(L);
        }
        last = &it->second;
        return *last;
    }

    // The next order m: cos(m phi), sin(m phi) from the previous order's
    // by angle addition (c1, s1 those of phi), and P_n^m(cos theta) of the
    // degrees m .. L-1 into P, from the sectoral Pmm (updated)
    inline void nextOrder
    (
        const recurrence& R,
        const int L,
        const int m,
        const double c,
        const double s,
        const double c1,
        const double s1,
        double& cm,
        double& sm,
        double& Pmm,
        double* P
    )
    {
        if (m)
        {
            const double cNext = cm*c1 - sm*s1;
            sm = sm*c1 + cm*s1;
            cm = cNext;
        }
        Pmm *= R.mm[m]*(m ? s : 1);
        P[m] = Pmm;
        const double* a = R.a.data() + m;
        const double* b = R.b.data() + m;
        for (int n = m + 1; n < L; ++n)
        {
            P[n] = a[n*L]*(c*P[n - 1] - (n > m + 1 ? b[n*L]*P[n - 2] : 0));
        }
    }

    // The colatitude kept off the poles
    inline double offPoles(const double theta)
    {
        const double pi = 3.14159265358979323846;
        return std::min(std::max(theta, 1e-7), pi - 1e-7);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphericalHarmonicSeries::evaluate
(
    const double* coeffs,
    const int L,
    const int nFields,
    const double theta,
    const double phi,
    double* f,
    double* fT,
    double* fP,
    double* fTT,
    double* fTP,
    double* fPP
)
{
    const double t = offPoles(theta);
    const double c = std::cos(t), s = std::sin(t);
    const double invS = 1/s, cotT = c*invS;
    const recurrence& R = factors(L);
    const bool dT = fT || fTT || fTP;

    for (int k = 0; k < nFields; ++k)
    {
        f[k] = 0;
        if (fT) fT[k] = 0;
        if (fP) fP[k] = 0;
        if (fTT) fTT[k] = 0;
        if (fTP) fTP[k] = 0;
        if (fPP) fPP[k] = 0;
    }

    // P_n^m, d/dtheta, d2/dtheta2 of one order m (degrees m .. L-1), in a
    // buffer kept between calls
    static thread_local std::vector<double> work;
    work.resize(3*size_t(L));
    double* P = work.data();
    double* dP = P + L;
    double* d2P = dP + L;

    // cos(m phi), sin(m phi) by the angle-addition recurrence
    const double c1 = std::cos(phi), s1 = std::sin(phi);
    double cm = 1, sm = 0;
    double Pmm = 1;
    for (int m = 0; m < L; ++m)
    {
        nextOrder(R, L, m, c, s, c1, s1, cm, sm, Pmm, P);
        if (dT)
        {
            const double* e = R.e.data() + m;
            const double m2s2 = double(m)*m*invS*invS;
            for (int n = m; n < L; ++n)
            {
                dP[n] =
                    (n*c*P[n] - (n > m ? e[n*L]*P[n - 1] : 0))*invS;
                d2P[n] =
                    -cotT*dP[n] + (m2s2 - double(n)*(n + 1))*P[n];
            }
        }

        // Each field's sums over the degrees of the cos and sin parts,
        // combined with cos(m phi), sin(m phi) once per order
        for (int k = 0; k < nFields; ++k)
        {
            const double* cf = coeffs + size_t(k)*L*L;
            double A0 = 0, B0 = 0, A1 = 0, B1 = 0, A2 = 0, B2 = 0;
            for (int n = m; n < L; ++n)
            {
                const double an = cf[sphericalHarmonicTransform::index(n, m)];
                const double bn =
                    m ? cf[sphericalHarmonicTransform::index(n, m, true)] : 0;
                A0 += P[n]*an;
                B0 += P[n]*bn;
                if (dT)
                {
                    A1 += dP[n]*an;
                    B1 += dP[n]*bn;
                    A2 += d2P[n]*an;
                    B2 += d2P[n]*bn;
                }
            }
            const double v0 = A0*cm + B0*sm;
            const double v1 = A1*cm + B1*sm;
            f[k] += v0;
            if (fT) fT[k] += v1;
            if (fP) fP[k] += m*(B0*cm - A0*sm);
            if (fTT) fTT[k] += A2*cm + B2*sm;
            if (fTP) fTP[k] += m*(B1*cm - A1*sm);
            if (fPP) fPP[k] -= double(m)*m*v0;
        }
    }
}


void Foam::sphericalHarmonicSeries::basis
(
    const int L,
    const double theta,
    const double phi,
    double* Y
)
{
    const double t = offPoles(theta);
    const double c = std::cos(t), s = std::sin(t);
    const double c1 = std::cos(phi), s1 = std::sin(phi);
    const recurrence& R = factors(L);
    static thread_local std::vector<double> P;
    P.resize(L);
    double cm = 1, sm = 0, Pmm = 1;
    for (int m = 0; m < L; ++m)
    {
        nextOrder(R, L, m, c, s, c1, s1, cm, sm, Pmm, P.data());
        for (int n = m; n < L; ++n)
        {
            Y[sphericalHarmonicTransform::index(n, m)] = P[n]*cm;
            if (m)
            {
                Y[sphericalHarmonicTransform::index(n, m, true)] = P[n]*sm;
            }
        }
    }
}


// ************************************************************************* //
