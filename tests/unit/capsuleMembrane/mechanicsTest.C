/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: membrane mechanics (laws, tension, bending,
  force density) against analytic solutions and published data
\*---------------------------------------------------------------------------*/

#include "catch2/catch.hpp"
#include "capsuleMembrane.H"
#include "neoHookean.H"
#include "Skalak.H"
#include "sphere.H"
#include "ellipsoid.H"
#include "biconcave.H"
#include "testShapes.H"
#include "mathematicalConstants.H"
#include "transform.H"

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

using namespace Foam;
using constant::mathematical::pi;

namespace
{
    // Principal tensions of a law for principal stretches l1, l2 (reference
    // orthonormal axes): T_a = c1 l_a^2 + c2
    void lawTensions
    (
        const membraneLaw& law, double l1, double l2, double& T1, double& T2
    )
    {
        const double I1 = l1*l1 + l2*l2 - 2, I2 = l1*l1*l2*l2 - 1;
        scalar c1, c2;
        law.tension(I1, I2, c1, c2);
        T1 = c1*l1*l1 + c2;
        T2 = c1*l2*l2 + c2;
    }

    // Random smooth perturbation of the coefficients, degrees 1 .. nMax
    void perturb(std::vector<double>& c, const int N, const int nMax,
                 const double amp, const unsigned seed)
    {
        std::mt19937 gen(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int f = 0; f < 3; ++f)
        {
            for (int n = 1; n <= nMax && n < N; ++n)
            {
                for (int k = n*n; k < (n + 1)*(n + 1); ++k)
                {
                    c[f*N*N + k] += amp*u(gen)/(n*n);
                }
            }
        }
    }

    std::string projectDir()
    {
        const char* d = std::getenv("GGEM_PROJECT_DIR");
        return d ? d : ".";
    }
}


TEST_CASE("no force in the reference state", "[mechanics]")
{
    const membraneLaws::neoHookean nh(1);
    const membraneLaws::Skalak sk(1, 5);
    const referenceShapes::sphere s(1);
    const referenceShapes::ellipsoid e(vector(1.2, 1, 0.7));
    const referenceShapes::biconcave rbc(1, vector(0.2072, 2.0026, -1.1228));

    for (const referenceShape* shape : {static_cast<const referenceShape*>(&s), static_cast<const referenceShape*>(&e), static_cast<const referenceShape*>(&rbc)})
    {
        for (const membraneLaw* law : {static_cast<const membraneLaw*>(&nh), static_cast<const membraneLaw*>(&sk)})
        {
            capsuleMembrane cm(16, 32, *law, 0.1, *shape, vector(1, 2, 3));
            cm.computeForces();
            INFO(shape->type() << " " << law->type());
            CHECK(cm.diag().maxForceDensity < 1e-9);
            CHECK(cm.diag().maxTension < 1e-11);
            CHECK(cm.diag().minTension > -1e-11);
        }
    }
}


TEST_CASE("no force after a rigid rotation of a non-spherical reference",
          "[mechanics]")
{
    // A tumbling capsule at small Ca is nearly a rotated reference: any
    // frame dependence of the tension or the bending load would act on it
    const membraneLaws::neoHookean nh(1);
    const membraneLaws::Skalak sk(1, 10);
    const referenceShapes::ellipsoid oblate(vector(1.26, 1.26, 0.63));
    const referenceShapes::biconcave rbc(1, vector(0.2072, 2.0026, -1.1228));

    // 0.7 rad about (1, 2, 3)/|.|: no symmetry axis of either shape
    const tensor R(Ra(vector(1, 2, 3)/mag(vector(1, 2, 3)), 0.7));

    for (const referenceShape* shape : {static_cast<const referenceShape*>(&oblate), static_cast<const referenceShape*>(&rbc)})
    {
        for (const membraneLaw* law : {static_cast<const membraneLaw*>(&nh), static_cast<const membraneLaw*>(&sk)})
        {
            const int N = 16;
            capsuleMembrane cm(N, 32, *law, 0.05, *shape, vector(1, 2, 3));
            std::vector<double> x(cm.coefficients());
            for (int k = 0; k < N*N; ++k)
            {
                const vector v(x[k], x[N*N + k], x[2*N*N + k]);
                const vector w = R & v;
                x[k] = w.x();
                x[N*N + k] = w.y();
                x[2*N*N + k] = w.z();
            }
            cm.setCoefficients(x);
            INFO(shape->type() << " " << law->type());
            cm.computeForces(true, false);
            CHECK(cm.diag().maxForceDensity < 1e-9);
            CHECK(cm.diag().maxTension < 1e-10);
            CHECK(cm.diag().minTension > -1e-10);
            cm.computeForces(false, true);
            CHECK(cm.diag().maxForceDensity < 1e-9);
        }
    }
}


TEST_CASE("uniform inflation: isotropic tension and the Laplace load of "
          "each law", "[mechanics]")
{
    const double R = 1.3, lambda = 1.08, C = 2;
    const membraneLaws::neoHookean nh(2);
    const membraneLaws::Skalak sk(2, C);
    const double Tnh = 2*(1 - std::pow(lambda, -6));
    const double Tsk = 2*(lambda*lambda - 1 + C*lambda*lambda*(std::pow(lambda, 4) - 1));

    const referenceShapes::sphere s(R);
    for (const auto& lawT : {std::make_pair(static_cast<const membraneLaw*>(&nh), Tnh), std::make_pair(static_cast<const membraneLaw*>(&sk), Tsk)})
    {
        capsuleMembrane cm(12, 24, *lawT.first, 0, s, Zero, lambda - 1);
        cm.computeForces();
        const double T = lawT.second;
        INFO(lawT.first->type() << ": T = " << T);
        CHECK(cm.diag().maxTension == Approx(T).epsilon(1e-12));
        CHECK(cm.diag().minTension == Approx(T).epsilon(1e-12));

        // F = -(2T/r) n, r = lambda R: inward, the Laplace pressure
        const pointField x(cm.points());
        double worst = 0;
        forAll(x, p)
        {
            const vector expected = -(2*T/(lambda*R))*x[p]/mag(x[p]);
            worst = std::max(worst, mag(cm.forceDensity()[p] - expected));
        }
        CHECK(worst < 1e-10*T);
        CHECK(mag(sum(cm.pointForces())) < 1e-12*T);
    }
}


TEST_CASE("affine stretch of a sphere: principal tensions at every point "
          "equal the law's for the local stretches", "[mechanics]")
{
    const tensor Fdef(1.3, 0.1, 0, 0.05, 0.9, 0, 0, 0, 1.1);
    const referenceShapes::sphere s(1);
    const testShapes::transformedShape shape(s, Fdef);
    const membraneLaws::neoHookean nh(1);
    const membraneLaws::Skalak sk(1, 1);

    for (const membraneLaw* law : {static_cast<const membraneLaw*>(&nh), static_cast<const membraneLaw*>(&sk)})
    {
        // Reference: the sphere; current: F applied to it
        capsuleMembrane cm(8, 16, *law, 0, s, Zero);
        const capsuleMembrane deformed(8, 16, *law, 0, shape, Zero);
        cm.setCoefficients(deformed.coefficients());
        cm.computeForces();
        const capsuleMembrane::surfaceFields fields(cm.fineFields());

        const sphericalHarmonicTransform& F = cm.fineTransform();
        double worst = 0;
        for (int i = 0; i < F.nLat(); ++i)
        {
            for (int j = 0; j < F.nLon(); ++j)
            {
                // Orthonormal tangent basis of the unit sphere at (t, p)
                const double t = F.theta()[i], p = F.phi()[j];
                const vector e1(std::cos(t)*std::cos(p), std::cos(t)*std::sin(p), -std::sin(t));
                const vector e2(-std::sin(p), std::cos(p), 0);
                const vector f1 = Fdef & e1, f2 = Fdef & e2;
                // stretches: singular values of [f1 f2]
                const double g11 = f1 & f1, g12 = f1 & f2, g22 = f2 & f2;
                const double h = 0.5*(g11 + g22), d = std::sqrt(0.25*sqr(g11 - g22) + g12*g12);
                double T1, T2;
                lawTensions(*law, std::sqrt(h + d), std::sqrt(h - d), T1, T2);
                const int k = i*F.nLon() + j;
                worst = std::max(worst, std::abs(fields.T1[k] - T1));
                worst = std::max(worst, std::abs(fields.T2[k] - T2));
            }
        }
        INFO(law->type());
        CHECK(worst < 1e-12);
    }
}


TEST_CASE("uniaxial tension of the laws: exact closed form and the published "
          "curves of Barthes-Biesel et al. 2002", "[mechanics]")
{
    const membraneLaws::neoHookean nh(1);
    const membraneLaws::Skalak sk1(1, 1);

    // T2 = 0 fixes the lateral stretch: solve by bisection
    auto uniaxial = [](const membraneLaw& law, const double e1)
    {
        const double l1 = std::sqrt(1 + 2*e1);
        double lo = 0.3, hi = 1.5, T1 = 0, T2 = 0;
        for (int it = 0; it < 200; ++it)
        {
            const double l2 = 0.5*(lo + hi);
            lawTensions(law, l1, l2, T1, T2);
            (T2 > 0 ? hi : lo) = l2;
        }
        return T1;
    };

    // neo-Hookean: l2 = l1^-1/2, T1 = l1^-1/2 (l1^2 - 1/l1)
    for (const double e1 : {0.05, 0.2, 0.5})
    {
        const double l1 = std::sqrt(1 + 2*e1);
        CHECK(uniaxial(nh, e1) == Approx((l1*l1 - 1/l1)/std::sqrt(l1)).epsilon(1e-12));
    }

    std::ifstream in(projectDir() + "/docs/refdata/bb2002_uniaxial_tension_digitized.csv");
    REQUIRE(in.good());
    std::string line;
    std::getline(in, line);
    double sq[2] = {0, 0}, worst[2] = {0, 0}, range[2] = {0, 0};
    int n[2] = {0, 0};
    while (std::getline(in, line))
    {
        std::stringstream ss(line.substr(line.rfind('"') + 2));
        std::string law, a, b;
        std::getline(ss, law, ',');
        std::getline(ss, a, ',');
        std::getline(ss, b, ',');
        const double e1 = std::stod(a), T1 = std::stod(b);
        const int k = (law == "neoHookean" ? 0 : 1);
        const double d = uniaxial(k == 0 ? static_cast<const membraneLaw&>(nh) : sk1, e1) - T1;
        sq[k] += d*d;
        worst[k] = std::max(worst[k], std::abs(d));
        range[k] = std::max(range[k], T1);
        ++n[k];
    }
    // The digitised curves lie 2-3% above the exact ones over the whole
    // range (an axis calibration of the digitisation): compare relative to
    // the range of each curve
    std::printf("\n  uniaxial tension vs Barthes-Biesel et al. 2002 (digitised), "
                "deviation / range of T1:\n"
                "    neoHookean: %d points, rms %.4f, max %.4f\n"
                "    Skalak C=1: %d points, rms %.4f, max %.4f\n",
                n[0], std::sqrt(sq[0]/n[0])/range[0], worst[0]/range[0],
                n[1], std::sqrt(sq[1]/n[1])/range[1], worst[1]/range[1]);
    REQUIRE(n[0] > 20);
    REQUIRE(n[1] > 20);
    for (int k = 0; k < 2; ++k)
    {
        CHECK(std::sqrt(sq[k]/n[k]) < 0.02*range[k]);
        CHECK(worst[k] < 0.04*range[k]);
    }
}


TEST_CASE("total force and torque vanish for random smooth deformations",
          "[mechanics]")
{
    // The bending load's torque vanishes only with the tension's
    // antisymmetric part of the moment balance: without it, 2e-3 of
    // sum |f| on the spheroid at any amplitude and N
    const referenceShapes::sphere s(1);
    const referenceShapes::ellipsoid oblate(vector(1.26, 1.26, 0.63));
    const membraneLaws::Skalak sk(1, 2);
    for (const referenceShape* shape : {static_cast<const referenceShape*>(&s), static_cast<const referenceShape*>(&oblate)})
    for (const double amp : {0.15, 1e-3})
    for (const double EB : {0.0, 0.05})
    {
        capsuleMembrane cm(16, 32, sk, EB, *shape, vector(0.5, 0, -1));
        std::vector<double> c = cm.coefficients();
        perturb(c, 16, 6, amp, 42);
        cm.setCoefficients(c);
        cm.computeForces();

        const pointField x(cm.points());
        const vectorField& f = cm.pointForces();
        const vector F = sum(f);
        const vector T = sum((x - cm.measures().centroid) ^ f);
        const double scale = sum(mag(f))*shape->radius();
        INFO(shape->type() << ", amplitude " << amp << ", bending modulus "
             << EB << ": |sum f| = " << mag(F) << ", |sum x^f| = " << mag(T)
             << ", sum|f| R = " << scale);
        // The bending load is evaluated in product form, (div q) n +
        // Q.grad n, not as one divergence: its integral vanishes to the
        // accuracy of the M-grid quadrature, not to round-off
        const double tol = (EB > 0 ? 1e-8 : 1e-10);
        CHECK(mag(F) < tol*sum(mag(f)));
        CHECK(mag(T) < 1e-8*scale);
    }
}


TEST_CASE("virtual work: int f.dx = -dE for the hyperelastic laws, "
          "converging spectrally in N", "[mechanics]")
{
    const referenceShapes::sphere s(1);
    const membraneLaws::neoHookean nh(1);
    const membraneLaws::Skalak sk(1, 3);

    std::printf("\n  virtual work: |sum f.dx + dE| / |dE|\n     N   neoHookean    Skalak\n");
    std::vector<double> errs[2];
    for (const int N : {8, 12, 16, 24})
    {
        std::printf("  %4d", N);
        int k = 0;
        for (const membraneLaw* law : {static_cast<const membraneLaw*>(&nh), static_cast<const membraneLaw*>(&sk)})
        {
            capsuleMembrane cm(N, 2*N, *law, 0, s, Zero);
            // a strongly deformed, non-band-limited state: a sphere mapped
            // by x -> x + 0.3 sin(2 y) e_x, projected onto degree < N
            const capsuleMembrane shaped(N, 2*N, *law, 0, s, Zero);
            pointField x(shaped.points());
            forAll(x, p)
            {
                x[p].x() += 0.3*std::sin(2*x[p].y()) + 0.2*x[p].z()*x[p].z();
            }
            cm.setPoints(x);
            cm.computeForces();
            const vectorField f(cm.pointForces());

            // smooth displacement of degree < N
            pointField dx(x.size());
            const pointField xc(cm.points());
            forAll(dx, p)
            {
                dx[p] = 1e-5*vector(std::cos(xc[p].y()), xc[p].x()*xc[p].z(), std::sin(xc[p].x() + 1));
            }
            const double work = sum(f & dx);

            capsuleMembrane plus(cm), minus(cm);
            plus.setPoints(xc + dx);
            minus.setPoints(xc - dx);
            const double dE = 0.5*(plus.strainEnergy() - minus.strainEnergy());

            const double err = std::abs(work + dE)/std::abs(dE);
            std::printf("  %11.2e", err);
            errs[k++].push_back(err);
        }
        std::printf("\n");
    }
    for (int k = 0; k < 2; ++k)
    {
        CHECK(errs[k].back() < 1e-6);
        CHECK(errs[k].back() < 1e-3*errs[k].front());
    }
}


TEST_CASE("bending: no load at the reference curvature; the linear law's "
          "load for a small Y_l perturbation of a sphere", "[mechanics]")
{
    const double R = 1.5, EB = 0.2;
    const membraneLaws::neoHookean nh(1);
    const referenceShapes::sphere s(R);

    // Rigid motion of the reference: no bending load
    {
        capsuleMembrane cm(12, 24, nh, EB, s, vector(1, 1, 1));
        cm.computeForces(false, true);
        CHECK(cm.diag().maxForceDensity < 1e-10);
    }

    // F_n = -E_B eps (l-1) l (l+1) (l+2) Y / R^3,
    // F_t =  E_B eps (l-1) (l+2) grad_1 Y / R^3   (docs/membrane.md)
    // The discrepancy must be the O(eps^2) of the nonlinear terms: it falls
    // tenfold from eps = 1e-5 to 1e-6
    auto loadError = [&](const int l, const int m, const double eps,
                         double& errN, double& errT)
    {
        const testShapes::perturbedSphere shape(R, eps, l, m);
        capsuleMembrane cm(16, 32, nh, EB, s, Zero);
        const capsuleMembrane shaped(16, 32, nh, EB, shape, Zero);
        cm.setCoefficients(shaped.coefficients());
        cm.computeForces(false, true);

        const sphericalHarmonicTransform& C = cm.coarseTransform();
        const double k = EB*eps/(R*R*R);
        double scaleN = 0, scaleT = 0;
        errN = errT = 0;
        for (int i = 0; i < C.nLat(); ++i)
        {
            const double t = C.theta()[i];
            const double P = associatedLegendreTable::value(l, m, std::cos(t));
            const double h = 1e-5;
            const double dP = (associatedLegendreTable::value(l, m, std::cos(t + h))
                - associatedLegendreTable::value(l, m, std::cos(t - h)))/(2*h);
            for (int j = 0; j < C.nLon(); ++j)
            {
                const double p = C.phi()[j];
                const vector er(std::sin(t)*std::cos(p), std::sin(t)*std::sin(p), std::cos(t));
                const vector et(std::cos(t)*std::cos(p), std::cos(t)*std::sin(p), -std::sin(t));
                const vector ep(-std::sin(p), std::cos(p), 0);
                const double Y = P*std::cos(m*p);
                const vector gradY = dP*std::cos(m*p)*et - m*P*std::sin(m*p)/std::sin(t)*ep;

                const double Fn = -k*(l - 1)*l*(l + 1)*(l + 2)*Y;
                const vector Ft = k*(l - 1)*(l + 2)*gradY;

                const vector F = cm.forceDensity()[i*C.nLon() + j];
                errN = std::max(errN, std::abs((F & er) - Fn));
                errT = std::max(errT, mag(F - (F & er)*er - Ft));
                scaleN = std::max(scaleN, std::abs(Fn));
                scaleT = std::max(scaleT, mag(Ft));
            }
        }
        // relative to the predicted load (to k for l = 1, whose load is 0)
        errN /= max(scaleN, k);
        errT /= max(scaleT, k);
    };

    std::printf("\n  bending load of r = R (1 + eps Y_l^1): relative error of the "
                "normal and tangential parts\n"
                "     l   normal (eps 1e-5, 1e-6)   tangential (eps 1e-5, 1e-6)\n");
    for (const int l : {1, 2, 3, 4, 6})
    {
        double n5, t5, n6, t6;
        loadError(l, 1, 1e-5, n5, t5);
        loadError(l, 1, 1e-6, n6, t6);
        std::printf("  %4d   %9.2e %9.2e       %9.2e %9.2e\n", l, n5, n6, t5, t6);
        CHECK(n6 < 1e-4);
        CHECK(t6 < 1e-4);
        CHECK(n6 < 0.2*n5);
        CHECK(t6 < 0.2*t5);
    }
}


TEST_CASE("de-aliasing: the force on strongly deformed shapes converges "
          "with M", "[mechanics]")
{
    const membraneLaws::neoHookean nh(1);
    const referenceShapes::sphere s(1);
    const referenceShapes::ellipsoid e3(vector(2.08, 0.693, 0.693));   // aspect 3, volume 4pi/3
    const testShapes::perturbedSphere bumpy(1, 0.05, 10, 3);
    const int N = 16;

    std::printf("\n  force density at the membrane points, max error against M = 6N\n"
                "      M     ellipsoid 3:1   Y_10^3 bump\n");
    std::vector<double> errs[2];
    const std::vector<int> Ms = {16, 24, 32, 48, 64};
    int k = 0;
    for (const referenceShape* shape : {static_cast<const referenceShape*>(&e3), static_cast<const referenceShape*>(&bumpy)})
    {
        const capsuleMembrane shaped(N, 96, nh, 0.01, *shape, Zero);
        capsuleMembrane ref(N, 96, nh, 0.01, s, Zero);
        ref.setCoefficients(shaped.coefficients());
        ref.computeForces();
        const double scale = max(mag(ref.forceDensity()));
        for (const int M : Ms)
        {
            capsuleMembrane cm(N, M, nh, 0.01, s, Zero);
            cm.setCoefficients(shaped.coefficients());
            cm.computeForces();
            errs[k].push_back(max(mag(cm.forceDensity() - ref.forceDensity()))/scale);
        }
        ++k;
    }
    for (size_t i = 0; i < Ms.size(); ++i)
    {
        std::printf("  %5d     %9.2e     %9.2e\n", Ms[i], errs[0][i], errs[1][i]);
    }
    for (int k = 0; k < 2; ++k)
    {
        // no upsampling (M = N) is far worse than M = 3N
        CHECK(errs[k][3] < 1e-2*errs[k][0]);
        CHECK(errs[k][4] < 1e-5);
    }
}


// ************************************************************************* //


TEST_CASE("the reference state released and rebuilt: forces, fields and "
          "strain energy bitwise those of the membrane that kept it",
          "[mechanics]")
{
    // A rank that does not own a capsule drops its reference state
    // (releaseReference); a new owner rebuilds it from the reference
    // coefficients, and must get the owner's numbers exactly
    const referenceShapes::biconcave rbc(1, vector(0.2072, 2.0026, -1.1228));
    const membraneLaws::Skalak sk(1, 10);
    capsuleMembrane kept(12, 24, sk, 0.0034, rbc, vector(0.2, -0.1, 0.3));
    std::vector<double> c = kept.coefficients();
    perturb(c, 12, 5, 0.08, 7);
    kept.setCoefficients(c);
    REQUIRE(!kept.holdsReference());    // built when first needed
    kept.computeForces();
    REQUIRE(kept.holdsReference());
    const scalar E = kept.strainEnergy();
    REQUIRE(E > 0);
    const capsuleMembrane::surfaceFields fk(kept.fineFields());
    REQUIRE(fk.T1.size() == size_t(kept.fineTransform().nPoints()));

    // Another rank's copy: the forces from the owner, then released
    capsuleMembrane other(kept);
    other.setCoefficients(kept.coefficients());     // no cached measures
    other.setForces(kept.pointForces(), kept.forceDensity(), kept.diag());
    other.releaseReference();
    CHECK(!other.holdsReference());

    // Its measures are still there, without the strain energy's reference
    const capsuleMembrane::shapeMeasures& m = other.measures();
    CHECK(m.volume == kept.measures().volume);
    CHECK(!other.holdsReference());

    // Asked for, the strain energy and the fields rebuild it, bitwise
    CHECK(other.strainEnergy() == E);
    CHECK(other.holdsReference());
    other.releaseReference();
    const capsuleMembrane::surfaceFields fo(other.fineFields());
    CHECK(other.holdsReference());
    REQUIRE(fo.T1.size() == fk.T1.size());
    bool same = true;
    for (size_t p = 0; p < fk.T1.size(); ++p)
    {
        same = same && fo.T1[p] == fk.T1[p] && fo.T2[p] == fk.T2[p]
            && fo.dilation[p] == fk.dilation[p] && fo.force[p] == fk.force[p];
    }
    CHECK(same);

    // The new owner's force evaluation after a release: bitwise
    other.releaseReference();
    other.computeForces();
    bool sameForces = true;
    forAll(kept.pointForces(), p)
    {
        sameForces = sameForces
            && other.pointForces()[p] == kept.pointForces()[p]
            && other.forceDensity()[p] == kept.forceDensity()[p];
    }
    CHECK(sameForces);
    CHECK(other.diag().maxTension == kept.diag().maxTension);
    CHECK(other.diag().maxDilation == kept.diag().maxDilation);
}
