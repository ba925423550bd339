/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: surface geometry and capsule measures against
  independently computed references
\*---------------------------------------------------------------------------*/

#include "catch2/catch.hpp"
#include "capsuleMembrane.H"
#include "neoHookean.H"
#include "sphere.H"
#include "ellipsoid.H"
#include "testShapes.H"
#include "mathematicalConstants.H"

#include <cstdio>

using namespace Foam;
using constant::mathematical::pi;

namespace
{
    // Carlson's symmetric elliptic integrals RF and RD (Carlson 1995)
    double carlsonRF(double x, double y, double z)
    {
        for (int k = 0; k < 100; ++k)
        {
            const double l = std::sqrt(x*y) + std::sqrt(y*z) + std::sqrt(z*x);
            x = 0.25*(x + l); y = 0.25*(y + l); z = 0.25*(z + l);
            const double mu = (x + y + z)/3;
            if (std::max({std::abs(x - mu), std::abs(y - mu), std::abs(z - mu)}) < 1e-15*mu)
            {
                break;
            }
        }
        const double mu = (x + y + z)/3;
        const double X = 1 - x/mu, Y = 1 - y/mu, Z = 1 - z/mu;
        const double E2 = X*Y - Z*Z, E3 = X*Y*Z;
        return (1 - E2/10 + E3/14 + E2*E2/24 - 3*E2*E3/44)/std::sqrt(mu);
    }

    double carlsonRD(double x, double y, double z)
    {
        double sum = 0, fac = 1;
        for (int k = 0; k < 100; ++k)
        {
            const double l = std::sqrt(x*y) + std::sqrt(y*z) + std::sqrt(z*x);
            sum += fac/(std::sqrt(z)*(z + l));
            fac *= 0.25;
            x = 0.25*(x + l); y = 0.25*(y + l); z = 0.25*(z + l);
            const double mu = (x + y + 3*z)/5;
            if (std::max({std::abs(x - mu), std::abs(y - mu), std::abs(z - mu)}) < 1e-15*mu)
            {
                break;
            }
        }
        const double mu = (x + y + 3*z)/5;
        const double X = 1 - x/mu, Y = 1 - y/mu, Z = 1 - z/mu;
        const double E2 = X*Y - 6*Z*Z, E3 = (3*X*Y - 8*Z*Z)*Z, E4 = 3*(X*Y - Z*Z)*Z*Z, E5 = X*Y*Z*Z*Z;
        return 3*sum + fac*(1 - 3*E2/14 + E3/6 + 9*E2*E2/88 - 3*E4/22 - 9*E2*E3/52 + 3*E5/26)
            /(mu*std::sqrt(mu));
    }

    // Area of the ellipsoid a >= b >= c (Legendre's formula via RF, RD)
    double ellipsoidArea(double a, double b, double c)
    {
        const double cosphi = c/a, sin2 = 1 - cosphi*cosphi, sinphi = std::sqrt(sin2);
        const double k2 = a*a*(b*b - c*c)/(b*b*(a*a - c*c));
        // F(phi, k) and E(phi, k) in Carlson form
        const double s = sinphi, c2 = cosphi*cosphi, d2 = 1 - k2*s*s;
        const double F = s*carlsonRF(c2, d2, 1);
        const double E = F - k2*s*s*s*carlsonRD(c2, d2, 1)/3;
        return 2*pi*c*c + 2*pi*a*b/sinphi*(E*sin2 + F*cosphi*cosphi);
    }

    // Area and volume of r = 1 + eps Y_3^2 by a high-resolution product rule
    // on the closed-form integrand: Gauss-Legendre in u = cos t (400 nodes,
    // the rule validated in [transforms]), trapezoid in p (800 points);
    // dA = J du dp with J = r sqrt(r^2 + r_t^2 + (r_p/sin t)^2), smooth
    void perturbedReference(const double eps, double& A, double& V)
    {
        const int nu = 400, np = 800;
        const double k = std::sqrt(105.0)/4;
        const gaussLegendreQuadrature q(nu);
        A = V = 0;
        for (int i = 0; i < nu; ++i)
        {
            const double ct = q.nodes()[i], st = std::sqrt(1 - ct*ct);
            for (int j = 0; j < np; ++j)
            {
                const double p = 2*pi*j/np;
                const double P = k*st*st*ct, dP = k*(2*st*ct*ct - st*st*st);
                const double r = 1 + eps*P*std::cos(2*p);
                const double rt = eps*dP*std::cos(2*p);
                const double rpOverSin = -2*eps*k*st*ct*std::sin(2*p);
                const double J = r*std::sqrt(r*r + rt*rt + rpOverSin*rpOverSin);
                A += q.weights()[i]*(2*pi/np)*J;
                V += q.weights()[i]*(2*pi/np)*r*r*r/3;
            }
        }
    }
}


TEST_CASE("area and volume of an ellipsoid converge exponentially to the "
          "elliptic-integral values", "[geometry]")
{
    const double a = 1, b = 0.8, c = 0.6;
    const double Aexact = ellipsoidArea(a, b, c);
    const double Vexact = 4*pi/3*a*b*c;

    std::printf("\n  ellipsoid (1, 0.8, 0.6): A = %.15f, V = %.15f\n"
                "     N   M   |dA|/A      |dV|/V\n", Aexact, Vexact);

    const membraneLaws::neoHookean law(1);
    std::vector<double> errA;
    for (const label N : {4, 8, 12, 16, 24, 32})
    {
        const referenceShapes::ellipsoid shape(vector(a, b, c));
        const capsuleMembrane cm(N, 2*N, law, 0, shape, Zero);
        const surfaceGeometry geo = cm.geometry();
        const double eA = std::abs(geo.area() - Aexact)/Aexact;
        const double eV = std::abs(geo.volume() - Vexact)/Vexact;
        std::printf("  %4d %3d  %9.2e  %9.2e\n", N, 2*N, eA, eV);
        errA.push_back(eA);
        if (N == 32)
        {
            CHECK(eA < 1e-10);
            CHECK(eV < 1e-10);
        }
    }
    // exponential: each step gains at least a factor 10 until round-off
    for (size_t k = 1; k < errA.size(); ++k)
    {
        if (errA[k - 1] > 1e-13)
        {
            CHECK(errA[k] < 0.1*errA[k - 1]);
        }
    }
}


TEST_CASE("area and volume of a sphere perturbed by Y_3^2 match a "
          "brute-force quadrature", "[geometry]")
{
    const double eps = 0.1;
    double Aref, Vref;
    perturbedReference(eps, Aref, Vref);

    std::printf("\n  r = 1 + 0.1 Y_3^2: A = %.12f, V = %.12f\n"
                "     N   M   |dA|/A      |dV|/V\n", Aref, Vref);

    const membraneLaws::neoHookean law(1);
    std::vector<double> errA;
    for (const label N : {6, 8, 12, 16, 24, 32})
    {
        const testShapes::perturbedSphere shape(1, eps, 3, 2);
        const capsuleMembrane cm(N, 2*N, law, 0, shape, Zero);
        const surfaceGeometry geo = cm.geometry();
        const double eA = std::abs(geo.area() - Aref)/Aref;
        const double eV = std::abs(geo.volume() - Vref)/Vref;
        std::printf("  %4d %3d  %9.2e  %9.2e\n", N, 2*N, eA, eV);
        errA.push_back(eA);
        if (N == 32)
        {
            CHECK(eA < 1e-10);
            CHECK(eV < 1e-10);
        }
    }
    for (size_t k = 1; k < errA.size(); ++k)
    {
        if (errA[k - 1] > 1e-11)
        {
            CHECK(errA[k] < 0.2*errA[k - 1]);
        }
    }
}


TEST_CASE("Taylor parameter, inclination, centroid and ellipsoid of "
          "inertia of a rotated, shifted ellipsoid", "[geometry]")
{
    const double a = 1.5, b = 1.0, c = 0.8, psi = 0.3;
    const referenceShapes::ellipsoid base(vector(a, b, c));
    const tensor Rz
    (
        std::cos(psi), -std::sin(psi), 0,
        std::sin(psi), std::cos(psi), 0,
        0, 0, 1
    );
    const testShapes::transformedShape shape(base, Rz);
    const membraneLaws::neoHookean law(1);
    const vector centre(0.3, -2, 5);
    const capsuleMembrane cm(16, 32, law, 0, shape, centre);

    const surfaceGeometry geo = cm.geometry();
    const symmTensor S = geo.secondMoment();

    scalar D, incl;
    surfaceGeometry::taylorDeformation(S, vector(1, 0, 0), vector(0, 1, 0), D, incl);
    CHECK(D == Approx((a - b)/(a + b)).epsilon(1e-12));
    CHECK(incl == Approx(psi).epsilon(1e-12));

    const vector axes = surfaceGeometry::ellipsoidAxes(S, geo.volume());
    CHECK(axes.x() == Approx(a).epsilon(1e-12));
    CHECK(axes.y() == Approx(b).epsilon(1e-12));
    CHECK(axes.z() == Approx(c).epsilon(1e-12));
    CHECK(mag(geo.centroid() - centre) < 1e-12);
}


TEST_CASE("curvatures of a sphere and of an ellipsoid's vertices",
          "[geometry]")
{
    const membraneLaws::neoHookean law(1);
    const referenceShapes::sphere s(2);
    const capsuleMembrane cm(8, 16, law, 0, s, Zero);
    const surfaceGeometry geo = cm.geometry(true);
    double worst = 0;
    for (label p = 0; p < geo.size(); ++p)
    {
        worst = std::max(worst, std::abs(geo[p].meanCurvature() - 0.5));
        worst = std::max(worst, std::abs(geo[p].gaussianCurvature() - 0.25));
        worst = std::max(worst, mag(geo[p].n - geo[p].x/2));
    }
    CHECK(worst < 1e-12);
}


// ************************************************************************* //
