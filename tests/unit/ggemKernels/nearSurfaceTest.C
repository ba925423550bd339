/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: the near-surface correction, the velocity a
  membrane's regularised point forces give at points of other surfaces a
  few 1/xi away.  The pieces alone (the series off the grid, the closest
  point, the plane layer's defect against its quadrature), then the whole
  against exact exterior Stokes flows: the translating sphere and the
  translating prolate spheroid (Chwang & Wu 1975, line singularities).
\*---------------------------------------------------------------------------*/

#include "catch2/catch.hpp"
#include "screenedStokeslet.H"
#include "sphericalHarmonicTransform.H"
#include "sphericalHarmonicSeries.H"
#include "surfaceGeometry.H"
#include "surfaceProjection.H"
#include "gaussLegendreQuadrature.H"
#include "mathematicalConstants.H"
#include "pointField.H"

#include <functional>
#include <iomanip>
#include <iostream>
#include <random>

using namespace Foam;
using constant::mathematical::pi;

namespace
{
    //- Coefficients (degree < N) of the ellipsoid with semi-axes s
    std::vector<double> ellipsoidCoeffs
    (
        const sphericalHarmonicTransform& sht,
        const vector& s
    )
    {
        const int np = sht.nPoints(), N = sht.L();
        std::vector<double> grid(3*np), coeffs(3*N*N);
        for (int i = 0; i < sht.nLat(); ++i)
        {
            for (int j = 0; j < sht.nLon(); ++j)
            {
                const int p = i*sht.nLon() + j;
                const double st = sht.sinTheta()[i], ct = sht.cosTheta()[i];
                grid[p] = s.x()*st*std::cos(sht.phi()[j]);
                grid[np + p] = s.y()*st*std::sin(sht.phi()[j]);
                grid[2*np + p] = s.z()*ct;
            }
        }
        sht.analyse(grid.data(), coeffs.data(), 3);
        return coeffs;
    }

    //- Point and outward normal of the ellipsoid at (theta, phi)
    void ellipsoidAt
    (
        const vector& s,
        const double t,
        const double p,
        point& X,
        vector& n
    )
    {
        X = point
        (
            s.x()*std::sin(t)*std::cos(p),
            s.y()*std::sin(t)*std::sin(p),
            s.z()*std::cos(t)
        );
        n = vector(X.x()/sqr(s.x()), X.y()/sqr(s.y()), X.z()/sqr(s.z()));
        n /= mag(n);
    }

    //- A membrane sampled on the N x 2N grid: points, normals, weights,
    //  and its projection with the given density at the points
    struct membraneSample
    {
        std::vector<vector> x, n;
        std::vector<double> w;
        std::unique_ptr<surfaceProjection> projection;
    };

    membraneSample sample
    (
        const sphericalHarmonicTransform& sht,
        const vector& s,
        const std::function<vector(const vector& x)>& density
    )
    {
        const std::vector<double> c(ellipsoidCoeffs(sht, s));
        const surfaceGeometry g(sht, c.data(), sht.L(), false);
        membraneSample S;
        vectorField n(g.size()), d(g.size());
        for (label p = 0; p < g.size(); ++p)
        {
            S.x.push_back(g[p].x);
            S.n.push_back(g[p].n);
            S.w.push_back(g[p].w);
            n[p] = g[p].n;
            d[p] = density(g[p].x);
        }
        S.projection.reset(new surfaceProjection(sht, c, n, d));
        return S;
    }

    //- The regularised sum of the density at x, and the same with the
    //  near-surface correction (as ggemCoupling::correctNearSurfaces)
    std::pair<vector, vector> nearVelocity
    (
        const screenedStokeslet& G,
        const membraneSample& S,
        const std::function<vector(const vector& x)>& density,
        const point& x
    )
    {
        vector u(Zero);
        for (size_t p = 0; p < S.x.size(); ++p)
        {
            u += G.regularisedVelocity(x - S.x[p], density(S.x[p])*S.w[p]);
        }
        const surfaceProjection::foot y = S.projection->nearest(x);
        const vector ft = y.density - (y.density & y.n)*y.n;
        return {u, u + G.planeDefect(y.distance)*ft};
    }
}


TEST_CASE("sphericalHarmonicSeries: equal to the synthesis on the grid, its "
          "derivatives those of the series", "[transforms][nearSurface]")
{
    const int L = 12;
    const sphericalHarmonicTransform sht(L);
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> U(-1, 1);
    std::vector<double> c(2*L*L);
    for (double& v : c)
    {
        v = U(gen);
    }
    const int np = sht.nPoints();
    std::vector<double> f(2*np), fT(2*np), fP(2*np);
    sphericalHarmonicTransform::derivatives d;
    d.f = f.data();
    d.fT = fT.data();
    d.fP = fP.data();
    sht.synthesise(c.data(), d, 2);

    double err = 0;
    for (int i = 0; i < sht.nLat(); i += 3)
    {
        for (int j = 0; j < sht.nLon(); j += 5)
        {
            const int p = i*sht.nLon() + j;
            double v[2], vT[2], vP[2];
            sphericalHarmonicSeries::evaluate
            (
                c.data(), L, 2, sht.theta()[i], sht.phi()[j], v, vT, vP
            );
            for (int k = 0; k < 2; ++k)
            {
                err = std::max(err, std::abs(v[k] - f[k*np + p]));
                err = std::max(err, std::abs(vT[k] - fT[k*np + p]));
                err = std::max(err, std::abs(vP[k] - fP[k*np + p]));
            }
        }
    }
    INFO("largest difference from the synthesis " << err);
    CHECK(err < 1e-12);

    // The second derivatives against fourth-order central differences of
    // the first (relative to the largest second derivative), off the grid
    // and near a pole (the closest-point search's Newton matrix), the
    // values alone equal to those with the derivatives, and the basis
    // functions summed with the coefficients equal to the series
    double e2 = 0, size2 = 0, eValue = 0, eBasis = 0;
    const double h = 1e-3;
    const double w[4] = {1, -8, 8, -1};     // at -2h, -h, h, 2h; /(12 h)
    const double o[4] = {-2, -1, 1, 2};
    for (const double t : {0.013, 0.4, 1.3, 2.9})
    {
        for (const double ph : {0.2, 2.5, 5.1})
        {
            double v[2], vT[2], vP[2], vTT[2], vTP[2], vPP[2], only[2];
            sphericalHarmonicSeries::evaluate
            (
                c.data(), L, 2, t, ph, v, vT, vP, vTT, vTP, vPP
            );
            sphericalHarmonicSeries::evaluate(c.data(), L, 2, t, ph, only);
            // The basis functions there, summed with the coefficients
            std::vector<double> Y(L*L);
            sphericalHarmonicSeries::basis(L, t, ph, Y.data());
            for (int k = 0; k < 2; ++k)
            {
                double sum = 0;
                for (int j = 0; j < L*L; ++j)
                {
                    sum += c[k*L*L + j]*Y[j];
                }
                eBasis = std::max(eBasis, std::abs(sum - v[k]));
            }
            // d/dtheta and d/dphi of (f_theta, f_phi), by differences
            double dT[2][2] = {{0, 0}, {0, 0}}, dP[2][2] = {{0, 0}, {0, 0}};
            for (int q = 0; q < 4; ++q)
            {
                double a[2], aT[2], aP[2], b[2], bT[2], bP[2];
                sphericalHarmonicSeries::evaluate
                (
                    c.data(), L, 2, t + o[q]*h, ph, a, aT, aP
                );
                sphericalHarmonicSeries::evaluate
                (
                    c.data(), L, 2, t, ph + o[q]*h, b, bT, bP
                );
                for (int k = 0; k < 2; ++k)
                {
                    dT[k][0] += w[q]*aT[k]/(12*h);
                    dT[k][1] += w[q]*aP[k]/(12*h);
                    dP[k][0] += w[q]*bT[k]/(12*h);
                    dP[k][1] += w[q]*bP[k]/(12*h);
                }
            }
            for (int k = 0; k < 2; ++k)
            {
                e2 = std::max(e2, std::abs(vTT[k] - dT[k][0]));
                e2 = std::max(e2, std::abs(vTP[k] - dT[k][1]));
                e2 = std::max(e2, std::abs(vTP[k] - dP[k][0]));
                e2 = std::max(e2, std::abs(vPP[k] - dP[k][1]));
                size2 = std::max
                (
                    size2,
                    std::max
                    (
                        std::abs(vTT[k]),
                        std::max(std::abs(vTP[k]), std::abs(vPP[k]))
                    )
                );
                eValue = std::max(eValue, std::abs(only[k] - v[k]));
            }
        }
    }
    INFO("second derivatives against differences " << e2/size2
         << " of the largest, " << size2 << "; values alone against with "
         << "derivatives " << eValue << "; the basis summed " << eBasis);
    CHECK(e2 < 1e-8*size2);
    CHECK(eValue == 0);
    CHECK(eBasis < 1e-12);
}


TEST_CASE("surfaceProjection: the closest point of an ellipsoid, poles "
          "included, and the density there", "[nearSurface]")
{
    // Semi-axes 1, 1.3, 2: the least radius of curvature 0.5 (a^2/c);
    // a point at h < 0.5 along the normal from X has X as its closest point
    const vector s(1, 1.3, 2);
    const sphericalHarmonicTransform sht(16);
    const auto density = [](const vector& x) { return vector(x.y(), -x.x(), x.z()*x.x()); };
    const membraneSample S = sample(sht, s, density);

    double eFoot = 0, eDist = 0, eNormal = 0, eDensity = 0;
    label notConverged = 0;
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<std::pair<double, double>> at{{0, 0}, {pi, 1}, {1e-3, 2}, {pi - 0.02, 4}};
    for (int k = 0; k < 200; ++k)
    {
        at.push_back({std::acos(1 - 2*U(gen)), 2*pi*U(gen)});
    }
    for (const auto& tp : at)
    {
        for (const double h : {0.0, 0.01, 0.1, 0.4, -0.05})
        {
            point X;
            vector n;
            ellipsoidAt(s, tp.first, tp.second, X, n);
            const surfaceProjection::foot y = S.projection->nearest(X + h*n);
            notConverged += !y.converged;

            eFoot = std::max(eFoot, mag(y.y - X));
            eDist = std::max(eDist, std::abs(y.distance - std::abs(h)));
            eNormal = std::max(eNormal, mag(y.n - n));
            // The density is a polynomial of degree 2 in x: represented
            // to the transform's accuracy at degree < 16
            eDensity = std::max(eDensity, mag(y.density - density(X)));
        }
    }
    INFO("foot " << eFoot << ", distance " << eDist << ", normal " << eNormal
         << ", density " << eDensity << ", not converged " << notConverged);
    CHECK(notConverged == 0);
    CHECK(eFoot < 1e-8);
    CHECK(eDist < 1e-8);
    CHECK(eNormal < 1e-8);
    CHECK(eDensity < 1e-8);
}


TEST_CASE("screenedStokeslet: the plane layer's defect against its quadrature",
          "[kernels][nearSurface]")
{
    // int over the plane z = 0 of (G - G_xi)(x - y).f at x = (0, 0, h):
    // by azimuthal symmetry the tangential part (f along x) is
    // int 2 pi rho [Gxx - Gxi_xx](rho) drho with x^2 -> rho^2/2, and the
    // normal part (f along z) integrates Gzz - Gxi_zz; Gauss-Legendre in
    // rho on [0, 12/xi] after the substitution rho = t^2 (smooth at h = 0)
    const double eta = 1.3, xi = 4;
    const screenedStokeslet G(eta, 1, xi, 4);
    const gaussLegendreQuadrature q(400);
    for (const double h : {0.0, 0.05, 0.1, 0.25, 0.5, 0.8})
    {
        double tangential = 0, normal = 0;
        const double tMax = std::sqrt(12/xi);
        for (int i = 0; i < 400; ++i)
        {
            const double t = 0.5*tMax*(q.nodes()[i] + 1);
            const double w = 0.5*tMax*q.weights()[i];
            const double rho = t*t, drho = 2*t*w;
            if (rho == 0 && h == 0) continue;
            // average over the azimuth of the (x, x) and (z, z) parts
            const double r = std::sqrt(rho*rho + h*h);
            const double c = 1/(8*pi*eta);
            const double xx = 0.5*rho*rho/(r*r), zz = h*h/(r*r);
            const double E = std::erf(xi*r)/r;
            const double B = 2*xi/std::sqrt(pi)*std::exp(-sqr(xi*r));
            const double Gxx = c*(1 + xx)/r, Gzz = c*(1 + zz)/r;
            const double Rxx = c*(E*(1 + xx) + B*(1 - xx));
            const double Rzz = c*(E*(1 + zz) + B*(1 - zz));
            tangential += 2*pi*rho*(Gxx - Rxx)*drho;
            normal += 2*pi*rho*(Gzz - Rzz)*drho;
        }
        INFO("h " << h << ": quadrature " << tangential << ", planeDefect "
             << G.planeDefect(h) << ", normal " << normal);
        CHECK(tangential == Approx(G.planeDefect(h)).margin(1e-9));
        CHECK(std::abs(normal) < 1e-9);
    }
    CHECK(G.planeDefect(0) == Approx(1/(4*std::sqrt(pi)*eta*xi)).epsilon(1e-14));
    CHECK(std::abs(G.planeDefect(G.planeDefectRange())) < 1e-5*G.planeDefect(0));
}


TEST_CASE("near-surface correction: a translating sphere and a prolate "
          "spheroid seen from outside, second order in 1/xi",
          "[kernels][nearSurface]")
{
    // Targets at h = 0.01 to 0.5 along the outward normal of 24 surface
    // points; error max |u - exact| over the targets relative to |U|.
    // Sphere (a = 1): traction 3 U/2, exact u = (3/4)[(1/r + 1/(3 r^3)) U
    // + (1/r^3 - 1/r^5)(x.U) x].  Prolate spheroid 1:1:2 moving along its
    // axis: traction F h_e/(4 pi a^2 c) (h_e as in localOperatorTest);
    // the exterior flow is the line of Stokeslets of uniform strength
    // alpha and potential doublets of strength beta (c_f^2 - s^2) on the
    // focal segment |s| < c_f (Chwang & Wu 1975), alpha and beta fitted to
    // u = U on the surface (the fit's residual checked: the form is exact,
    // and beta/alpha = -(1 - e^2)/(2 e^2) as theirs)
    const double a = 1, c = 2;
    const double e = std::sqrt(1 - a*a/(c*c));
    const double cf = c*e;
    const double Le = std::log((1 + e)/(1 - e));
    const double Kaxial = 16*pi*c*e*e*e/((1 + e*e)*Le - 2*e);
    const vector U(0, 0, 1);
    const gaussLegendreQuadrature line(200);

    // The line's velocity per unit alpha and per unit beta at x
    const auto lineFlow = [&](const point& x, vector& uS, vector& uD)
    {
        uS = Zero;
        uD = Zero;
        for (int i = 0; i < 200; ++i)
        {
            const double sl = cf*line.nodes()[i];
            const double w = cf*line.weights()[i];
            const vector r = x - point(0, 0, sl);
            const double mr = mag(r);
            uS += w*(U/mr + (U & r)*r/(mr*mr*mr));
            uD += w*(cf*cf - sl*sl)
               *(-U/(mr*mr*mr) + 3*(U & r)*r/(mr*mr*mr*mr*mr));
        }
    };

    // Fit alpha, beta (least squares over 40 surface points)
    double M11 = 0, M12 = 0, M22 = 0, r1 = 0, r2 = 0;
    std::vector<std::pair<vector, vector>> fitData;
    std::vector<point> fitPoints;
    for (int k = 0; k < 40; ++k)
    {
        point X;
        vector n;
        ellipsoidAt(vector(a, a, c), pi*(k + 0.5)/40, 0.7*k, X, n);
        vector uS, uD;
        lineFlow(X, uS, uD);
        M11 += uS & uS;
        M12 += uS & uD;
        M22 += uD & uD;
        r1 += uS & U;
        r2 += uD & U;
        fitData.push_back({uS, uD});
    }
    const double det = M11*M22 - M12*M12;
    const double alpha = (M22*r1 - M12*r2)/det;
    const double beta = (M11*r2 - M12*r1)/det;
    double fitResidual = 0;
    for (const auto& d : fitData)
    {
        fitResidual = std::max(fitResidual, mag(alpha*d.first + beta*d.second - U));
    }
    INFO("Chwang & Wu line: alpha " << alpha << ", beta " << beta
         << ", residual on the surface " << fitResidual);
    REQUIRE(fitResidual < 1e-10);
    CHECK(beta/alpha == Approx(-(1 - e*e)/(2*e*e)).epsilon(1e-9));
    // Its force, 8 pi eta alpha 2 c_f, is the drag K U
    CHECK(8*pi*alpha*2*cf == Approx(Kaxial).epsilon(1e-9));

    struct body
    {
        std::string name;
        vector s;
        std::function<vector(const vector&)> density;
        std::function<vector(const point&)> exact;
    };
    const std::vector<body> bodies
    {
        {
            "sphere", vector(1, 1, 1),
            [&U](const vector&) { return 1.5*U; },
            [&U](const point& x)
            {
                const double r = mag(x);
                return 0.75*((1/r + 1/(3*r*r*r))*U + (1/(r*r*r) - 1/pow(r, 5))*(x & U)*x);
            }
        },
        {
            "spheroid 1:1:2", vector(a, a, c),
            [&](const vector& x)
            {
                const double h = 1/std::sqrt
                (
                    sqr(x.x()/(a*a)) + sqr(x.y()/(a*a)) + sqr(x.z()/(c*c))
                );
                return Kaxial*U*h/(4*pi*a*a*c);
            },
            [&](const point& x)
            {
                vector uS, uD;
                lineFlow(x, uS, uD);
                return vector(alpha*uS + beta*uD);
            }
        }
    };

    const std::vector<double> hs{0.01, 0.03, 0.1, 0.2, 0.3, 0.5};
    std::cout << "\nNear-surface velocity, targets at h = 0.01-0.5 along the normal:"
              << " max |u - exact|/|U|\n" << std::setw(16) << "body" << std::setw(5) << "N"
              << std::setw(6) << "xi" << std::setw(14) << "regularised"
              << std::setw(12) << "corrected" << "\n";
    for (const body& b : bodies)
    {
        std::vector<double> eReg, eCor;
        for (const int N : {16, 24, 32})
        {
            const double xi = N/4.0;
            const screenedStokeslet G(1, 0.5, xi, 4);
            const sphericalHarmonicTransform sht(N);
            const membraneSample S = sample(sht, b.s, b.density);
            double er = 0, ec = 0;
            for (int k = 0; k < 24; ++k)
            {
                point X;
                vector n;
                ellipsoidAt(b.s, pi*(k + 0.37)/24, 1.3*k, X, n);
                for (const double h : hs)
                {
                    const point x = X + h*n;
                    const auto u = nearVelocity(G, S, b.density, x);
                    const vector ue = b.exact(x);
                    er = std::max(er, mag(u.first - ue)/mag(U));
                    ec = std::max(ec, mag(u.second - ue)/mag(U));
                }
            }
            eReg.push_back(er);
            eCor.push_back(ec);
            std::cout << std::setw(16) << b.name << std::setw(5) << N << std::setw(6) << xi
                      << std::setw(14) << std::setprecision(3) << er
                      << std::setw(12) << ec << "\n";
        }
        INFO(b.name << ": regularised " << eReg[0] << " " << eReg[1] << " " << eReg[2]
             << ", corrected " << eCor[0] << " " << eCor[1] << " " << eCor[2]);
        // The sum alone: first order (N 16 -> 32 halves 1/xi)
        CHECK(eReg[0]/eReg[2] == Approx(2).epsilon(0.3));
        // Corrected: second order; what is left is the curvature's term,
        // (kappa/xi)^2: 0.45% on the sphere at the default, 1.1% where the
        // spheroid's radius of curvature is a/2 (measured 0.449%, 1.07%)
        CHECK(eCor[0]/eCor[2] > 3.2);
        CHECK(eCor[0] < (b.name == "sphere" ? 0.11 : 0.36)*eReg[0]);
        CHECK(eCor[0] < (b.name == "sphere" ? 0.005 : 0.012));
    }
}
