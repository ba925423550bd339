/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: the GGEM kernels (screened and regularised
  Stokeslets, the tabulated local and regularised kernels, the cell list,
  the symmetric pair sums) against their
  closed forms, limits and brute force
\*---------------------------------------------------------------------------*/

#include "catch2/catch.hpp"
#include "screenedStokeslet.H"
#include "radialTable.H"
#include "radialTablePair.H"
#include "pointBins.H"
#include "localPairSum.H"
#include "regularisedPairSum.H"
#include "screenedForcing.H"
#include "mathematicalConstants.H"

#include <random>
#include <set>

using namespace Foam;
using constant::mathematical::pi;

namespace
{
    double maxAbs(const symmTensor& t)
    {
        return cmptMax(cmptMag(t));
    }
}


TEST_CASE("radialTable: exact for cubics, h^4 for smooth functions", "[kernels]")
{
    // An even cubic in r is not a polynomial through r = 0; use the range
    // away from the first interval for the exactness check
    const auto cubic = [](const scalar r) { return 1 + 2*r - 3*r*r + 0.5*r*r*r; };
    const radialTable tc(cubic, 2.0, 64);
    double err = 0;
    for (int k = 0; k <= 1000; ++k)
    {
        const scalar r = 2*0.05 + (2.0 - 2*0.05)*k/1000.0;   // beyond 3 h
        err = std::max(err, std::abs(tc(r) - cubic(r)));
    }
    CHECK(err < 1e-12);

    // A Gaussian (even): the error falls as h^4
    const auto g = [](const scalar r) { return std::exp(-4*r*r); };
    double e1 = 0, e2 = 0;
    const radialTable t1(g, 2.0, 100), t2(g, 2.0, 200);
    for (int k = 0; k <= 4000; ++k)
    {
        const scalar r = 2.0*k/4000.0;
        e1 = std::max(e1, std::abs(t1(r) - g(r)));
        e2 = std::max(e2, std::abs(t2(r) - g(r)));
    }
    INFO("errors " << e1 << " " << e2);
    CHECK(e1 < 1e-6);
    CHECK(e1/e2 > 12);      // 16 for a fourth-order error
    CHECK(t1(0) == Approx(1).margin(1e-14));
    CHECK(t1(2.0) == Approx(g(2.0)).margin(1e-9));

    // Not even (a function of r^2 against r^2): exact for a cubic over the
    // whole range, the first interval included (its node below 0 is the
    // cubic's own), where the even table's fold is not
    const radialTable tq(cubic, 2.0, 64, false), te(cubic, 2.0, 64);
    double eq = 0, ee = 0;
    for (int k = 0; k <= 1000; ++k)
    {
        const scalar r = 2.0*k/1000.0;
        eq = std::max(eq, std::abs(tq(r) - cubic(r)));
        ee = std::max(ee, std::abs(te(r) - cubic(r)));
    }
    INFO("cubic, not even: " << eq << ", even: " << ee);
    CHECK(eq < 1e-12);
    CHECK(ee > 1e-4);
}


TEST_CASE("radialTablePair: two radialTables on the same nodes, read together", "[kernels]")
{
    // Against the two radialTables it is made of (the same interpolant, to
    // the rounding of its sums) and against the functions (the h^4 error);
    // at r = 0 too; tables on different nodes are refused
    const auto a = [](const scalar r) { return std::exp(-4*r*r); };
    const auto b = [](const scalar r) { return (1 - r*r)*std::exp(-r*r); };
    const radialTable ta(a, 2.0, 100), tb(b, 2.0, 100);
    const radialTablePair tab(ta, tb);
    CHECK(tab.size() == 100);
    CHECK(tab.rMax() == Approx(2.0));
    double vsTables = 0, vsFunctions = 0;
    for (int k = 0; k <= 4000; ++k)
    {
        const scalar r = 2.0*k/4000.0;
        scalar A, B;
        tab.evaluate(r, A, B);
        vsTables = std::max({vsTables, std::abs(A - ta(r)), std::abs(B - tb(r))});
        vsFunctions =
            std::max({vsFunctions, std::abs(A - a(r)), std::abs(B - b(r))});
    }
    INFO("against the tables " << vsTables << ", the functions " << vsFunctions);
    CHECK(vsTables < 1e-15);
    CHECK(vsFunctions < 1e-6);
    scalar A0, B0;
    tab.evaluate(0, A0, B0);
    CHECK(A0 == Approx(1).margin(1e-14));
    CHECK(B0 == Approx(1).margin(1e-14));
    const radialTable other(b, 2.0, 120);
    CHECK_THROWS(radialTablePair(ta, other));
}


TEST_CASE("screenedStokeslet: tabulated local velocity against the direct kernel", "[kernels]")
{
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1, 1);
    const double cases[][2] = {{2, 3}, {2, 4}, {1, 3}, {2, 6}, {1.5, 8}, {1, 12}};
    for (const auto& c : cases)
    {
        const scalar alpha = c[0], xi = c[1];
        const screenedStokeslet G(1.3, alpha, xi);
        const scalar scale = maxAbs(G.local(vector(0, 0, 0)));
        double err = 0;
        for (int k = 0; k < 20000; ++k)
        {
            vector r(u(gen), u(gen), u(gen));
            r *= G.cutoff()*std::pow(std::abs(u(gen)), 1.5)/max(mag(r), 1e-300);
            const vector f(u(gen), u(gen), u(gen));
            const vector exact = G.local(r) & f;
            err = std::max(err, mag(G.localVelocity(r, f) - exact)/(scale*mag(f)));
        }
        INFO("alpha " << alpha << " xi " << xi << ": max error " << err);
        CHECK(err < 1e-11);

        // At and near r = 0, where the coefficient of r r is a 0/0 limit
        const vector f(0.3, -1, 0.7);
        const vector u0 = G.localVelocity(vector::zero, f);
        const vector uExact = 4/std::sqrt(pi)/(8*pi*1.3)*(xi - alpha)*f;
        CHECK(mag(u0 - uExact) < 1e-12*mag(uExact));
        CHECK(mag(G.localVelocity(vector(1e-7, 0, 0), f) - u0) < 1e-9*mag(u0));

        // Beyond the cut-off: nothing
        CHECK(mag(G.localVelocity(vector(G.cutoff()*1.0001, 0, 0), f)) == 0);
    }
}


TEST_CASE("screenedStokeslet: the GGEM split and its limits", "[kernels]")
{
    const scalar eta = 0.7;
    const screenedStokeslet G(eta, 2, 5);

    // G_l = G_xi - G_alpha
    const vector r(0.31, -0.22, 0.4);
    CHECK(maxAbs(G.local(r) - (G.regularised(r) - G.global(r))) < 1e-14);

    // A wide-open regularisation is the Stokeslet I/r + rr/r^3 over 8 pi eta
    const screenedStokeslet sharp(eta, 1, 40);
    const vector x(0.6, 0.5, -0.8);
    const scalar mx = mag(x);
    const symmTensor S((symmTensor::I/mx + sqr(x)/(mx*mx*mx))/(8*pi*eta));
    CHECK(maxAbs(sharp.regularised(x) - S) < 1e-12*maxAbs(S));
    CHECK(maxAbs(sharp.stokeslet(x) - S) < 1e-14*maxAbs(S));

    // The screening function has unit integral (eq. 3): 4 pi int r^2 g dr
    const int n = 20000;
    const scalar R = G.cutoff()*1.5, h = R/n;
    double I = 0;
    for (int k = 0; k <= n; ++k)
    {
        const scalar rk = k*h;
        const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        I += w*4*pi*rk*rk*G.screening(rk*rk);
    }
    I *= h/3;
    CHECK(I == Approx(1).epsilon(1e-9));

    // Beyond the cut-off the local kernel is below 5e-7 of its value at 0
    const vector rc(G.cutoff(), 0, 0);
    CHECK(maxAbs(G.local(rc)) < 5e-7*maxAbs(G.local(vector::zero)));
}


TEST_CASE("pointBins: the neighbours are those of brute force, any bin size, of a part of the points in refined bins too", "[kernels]")
{
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-3, 3);
    pointField pts(2000);
    forAll(pts, i)
    {
        pts[i] = point(u(gen), 0.5*u(gen), 2*u(gen));
    }
    for (const scalar radius : {0.4, 1.0, 2.5})
    {
        for (const scalar binFraction : {1.0, 0.5, 0.3})
        {
            const pointBins bins(pts, radius*binFraction);
            int mismatches = 0;
            for (int q = 0; q < 100; ++q)
            {
                const point x(1.2*u(gen), u(gen), u(gen));
                std::set<label> found, expected;
                bins.forNeighbours
                (
                    x, radius,
                    [&](const label i, const vector& r, const scalar r2)
                    {
                        found.insert(i);
                        if (mag(r - (x - pts[i])) > 1e-14 || std::abs(r2 - magSqr(r)) > 1e-14)
                        {
                            ++mismatches;
                        }
                    }
                );
                forAll(pts, i)
                {
                    if (magSqr(x - pts[i]) < radius*radius)
                    {
                        expected.insert(i);
                    }
                }
                mismatches += (found != expected);
            }
            INFO("radius " << radius << ", bins " << binFraction << " of it");
            CHECK(mismatches == 0);

            // forEachBin: every point once, each run within one bin
            const scalar h = radius*binFraction;
            const point o(boundBox(pts, false).min());
            labelList seen(pts.size(), 0);
            int mixed = 0;
            bins.forEachBin
            (
                [&](const label first, const label last)
                {
                    const point& p0 = bins.sortedPoints()[first];
                    for (label k = first; k < last; ++k)
                    {
                        const point& p = bins.sortedPoints()[k];
                        ++seen[bins.sortedIndex()[k]];
                        for (direction d = 0; d < 3; ++d)
                        {
                            mixed +=
                                label((p[d] - o[d])/h) != label((p0[d] - o[d])/h);
                        }
                    }
                }
            );
            CHECK(min(seen) == 1);
            CHECK(max(seen) == 1);
            CHECK(mixed == 0);

            // A part of the points (every third), its bins refined: the
            // neighbours among that part, each bin's points in their
            // original order
            boolList part(pts.size(), false);
            forAll(part, i)
            {
                part[i] = (i % 3 == 0);
            }
            for (const label refine : {1, 2, 3})
            {
                const pointBins sub(bins, part, refine);
                int subMismatches = 0, unordered = 0;
                for (int q = 0; q < 50; ++q)
                {
                    const point x(1.2*u(gen), u(gen), u(gen));
                    std::set<label> found, expected;
                    sub.forNeighbours
                    (
                        x, radius,
                        [&](const label i, const vector&, const scalar)
                        {
                            found.insert(i);
                        }
                    );
                    forAll(pts, i)
                    {
                        if (part[i] && magSqr(x - pts[i]) < radius*radius)
                        {
                            expected.insert(i);
                        }
                    }
                    subMismatches += (found != expected);
                }
                const scalar hs = h/refine;
                sub.forEachBin
                (
                    [&](const label first, const label last)
                    {
                        for (label k = first + 1; k < last; ++k)
                        {
                            unordered +=
                                sub.sortedIndex()[k] < sub.sortedIndex()[k - 1];
                            const point& p = sub.sortedPoints()[k];
                            const point& p0 = sub.sortedPoints()[first];
                            for (direction d = 0; d < 3; ++d)
                            {
                                unordered +=
                                    label((p[d] - o[d])/hs)
                                 != label((p0[d] - o[d])/hs);
                            }
                        }
                    }
                );
                INFO("a third of the points, bins refined by " << refine);
                CHECK(sub.size() == (pts.size() + 2)/3);
                CHECK(subMismatches == 0);
                CHECK(unordered == 0);
            }
        }
    }
}




TEST_CASE("localVelocityAt: u_l at any targets equals the direct sum over "
          "every source within the cut-off", "[kernels]")
{
    // Sources in a 4 x 4 x 4 box (cut-off 2); targets inside it, near and
    // beyond its faces, and beyond the cut-off of every source (zero), in
    // the bins of half the cut-off and in those bins cut in eight
    const screenedStokeslet G(1.0, 1.0, 3.0, 2.0);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u01(0, 1);
    pointField y(400);
    vectorField f(y.size());
    forAll(y, j)
    {
        y[j] = point(4*u01(rng), 4*u01(rng), 4*u01(rng));
        f[j] = vector(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5);
    }
    pointField targets(200);
    forAll(targets, t)
    {
        targets[t] = point(-3 + 10*u01(rng), -3 + 10*u01(rng), 4*u01(rng));
    }
    const pointBins bins(y, 1.0);
    const pointBins refined(bins, boolList(y.size(), true), 2);
    for (const pointBins* b : {&bins, &refined})
    {
        const vectorField u(localVelocityAt(G, *b, f, targets));
        double err = 0, size = 0;
        label zero = 0;
        forAll(targets, t)
        {
            vector direct(Zero);
            bool reached = false;
            forAll(y, j)
            {
                const vector r(targets[t] - y[j]);
                if (magSqr(r) < sqr(G.cutoff()))
                {
                    direct += G.local(r) & f[j];
                    reached = true;
                }
            }
            zero += !reached && u[t] == vector::zero;
            err = std::max(err, double(mag(u[t] - direct)));
            size = std::max(size, double(mag(direct)));
        }
        INFO("largest difference " << err/size << " of the largest, "
             << zero << " targets out of reach");
        CHECK(err < 1e-10*size);
        CHECK(zero > 10);
    }
}


TEST_CASE("localPairSum: the symmetric pair sum equals the one-sided sum, images included", "[kernels]")
{
    // 300 points in a 4 x 4 x 4 box periodic in x and z (cut-off 2 spans
    // half of it), with their images by -+4 in x and z, and two fixed
    // sources that are not targets
    const screenedStokeslet G(1.0, 1.0, 3.0, 2.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u01(0, 1);
    const label nTargets = 300, nReal = 302;
    pointField real(nReal);
    vectorField f(nReal);
    forAll(real, i)
    {
        real[i] = point(4*u01(rng), 4*u01(rng), 4*u01(rng));
        f[i] = vector(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5);
    }
    DynamicList<point> sources;
    DynamicList<vector> forces;
    for (const scalar sx : {0.0, -4.0, 4.0})
    {
        for (const scalar sz : {0.0, -4.0, 4.0})
        {
            forAll(real, i)
            {
                sources.append(real[i] + vector(sx, 0, sz));
                forces.append(f[i]);
            }
        }
    }
    const pointBins bins(sources, 1.0);
    labelList origin(sources.size());
    forAll(origin, j)
    {
        origin[j] = j % nReal;
    }
    const pointField x(SubList<point>(real, nTargets));
    const vectorField pair(localPairSum(G, bins, forces, origin, x));

    double err = 0, size = 0;
    forAll(x, i)
    {
        vector one(Zero);
        bins.forNeighbours
        (
            x[i],
            G.cutoff(),
            [&](const label j, const vector& r, const scalar)
            {
                one += G.localVelocity(r, forces[j]);
            }
        );
        err = std::max(err, double(mag(pair[i] - one)));
        size = std::max(size, double(mag(one)));
    }
    INFO("max difference " << err << " of " << size);
    CHECK(size > 0);
    CHECK(err < 1e-13*size);

    // Split by a mask (the ranks' shares of the targets, in blocks as
    // capsules are): the two parts sum to the whole, neither alone does
    boolList even(nTargets), odd(nTargets);
    forAll(even, i)
    {
        even[i] = (i/30) % 2 == 0;
        odd[i] = !even[i];
    }
    const vectorField a(localPairSum(G, bins, forces, origin, x, even));
    const vectorField b(localPairSum(G, bins, forces, origin, x, odd));
    double errSplit = 0, errPart = 0;
    forAll(x, i)
    {
        errSplit = std::max(errSplit, double(mag(a[i] + b[i] - pair[i])));
        errPart = std::max(errPart, double(mag(a[i] - pair[i])));
    }
    INFO("split: " << errSplit << ", one part alone off by " << errPart);
    CHECK(errSplit < 1e-13*size);
    CHECK(errPart > 1e-3*size);

    // Only the images within the cut-off of the targets' box (as the
    // coupling keeps them), in the bins of the whole set's box: the same
    // sum bitwise, from fewer sources
    boundBox reach(x, false);
    reach.min() -= vector::uniform(G.cutoff());
    reach.max() += vector::uniform(G.cutoff());
    DynamicList<point> kept;
    DynamicList<vector> keptForces;
    DynamicList<label> keptOrigin;
    forAll(sources, j)
    {
        if (j < nReal || reach.contains(sources[j]))
        {
            kept.append(sources[j]);
            keptForces.append(forces[j]);
            keptOrigin.append(origin[j]);
        }
    }
    const pointBins keptBins(kept, 1.0, boundBox(sources, false));
    const vectorField c(localPairSum(G, keptBins, keptForces, keptOrigin, x));
    label different = 0;
    forAll(x, i)
    {
        different += (c[i] != pair[i]);
    }
    INFO(kept.size() << " of " << sources.size() << " sources kept");
    CHECK(kept.size() < sources.size());
    CHECK(different == 0);

    // In bins of their own box the order of the sums changes: round-off
    const pointBins ownBins(kept, 1.0);
    const vectorField d(localPairSum(G, ownBins, keptForces, keptOrigin, x));
    double errOwn = 0;
    forAll(x, i)
    {
        errOwn = std::max(errOwn, double(mag(d[i] - pair[i])));
    }
    CHECK(errOwn < 1e-13*size);

    // Two ranks split at x = 2, each holding only the sources within the
    // cut-off of its half (its points and its ghosts, real or images, the
    // fixed forces after the points): each rank's part bitwise that of its
    // mask over all the sources, the parts summing to the whole, and each
    // rank holding fewer sources than all
    const boundBox all(sources, false);
    vectorField parts(nTargets, Zero);
    for (const label rank : {0, 1})
    {
        boundBox half(point(2*rank, 0, 0), point(2*rank + 2, 4, 4));
        boolList mask(nTargets);
        forAll(mask, i)
        {
            mask[i] = (x[i].x() >= 2) == (rank == 1);
        }
        half.min() -= vector::uniform(G.cutoff());
        half.max() += vector::uniform(G.cutoff());
        DynamicList<point> held;
        DynamicList<vector> heldForces;
        DynamicList<label> heldOrigin;
        // Points, then fixed forces, then images: the order of all
        for (const label pass : {0, 1, 2})
        {
            forAll(sources, j)
            {
                const bool image = j >= nReal;
                const bool fixed = !image && j >= nTargets;
                if
                (
                    (pass == 0 && !image && !fixed)
                 || (pass == 1 && fixed)
                 || (pass == 2 && image)
                )
                {
                    if (half.contains(sources[j]))
                    {
                        held.append(sources[j]);
                        heldForces.append(forces[j]);
                        heldOrigin.append(origin[j]);
                    }
                }
            }
        }
        label nHeldPoints = 0;
        while (nHeldPoints < held.size() && heldOrigin[nHeldPoints] < nTargets)
        {
            ++nHeldPoints;
        }
        const pointBins heldBins(held, 1.0, all);
        const vectorField part
        (
            localPairSum
            (
                G, heldBins, heldForces, heldOrigin,
                SubList<point>(held, nHeldPoints), nTargets, mask
            )
        );
        const pointBins allBins(sources, 1.0, all);
        const vectorField full
        (
            localPairSum(G, allBins, forces, origin, x, mask)
        );
        label differ = 0;
        forAll(part, i)
        {
            differ += (part[i] != full[i]);
        }
        INFO("rank " << rank << ": " << held.size() << " of "
            << sources.size() << " sources held");
        CHECK(held.size() < 0.8*sources.size());
        CHECK(differ == 0);
        parts += part;
    }
    double errRanks = 0;
    forAll(x, i)
    {
        errRanks = std::max(errRanks, double(mag(parts[i] - pair[i])));
    }
    CHECK(errRanks < 1e-13*size);
}


TEST_CASE("screenedStokeslet: tabulated regularised velocity against the direct kernel", "[kernels]")
{
    // Within the table (xi r < 6.5), across its end and far beyond it
    // (where it is the Stokeslet), relative to the kernel at that distance
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (const scalar xi : {2.0, 4.0, 9.0})
    {
        const screenedStokeslet G(0.8, 1.0, xi);
        double errNear = 0, errFar = 0;
        for (int k = 0; k < 20000; ++k)
        {
            vector r(u(gen), u(gen), u(gen));
            const scalar d = (k % 2 ? 8.0/xi*std::abs(u(gen)) : 100*std::abs(u(gen)));
            r *= d/max(mag(r), 1e-300);
            const vector f(u(gen), u(gen), u(gen));
            const symmTensor S(G.regularised(r));
            const vector exact = S & f;
            const double e = mag(G.regularisedVelocity(r, f) - exact)
                /(maxAbs(S)*mag(f));
            (xi*d < 6.5 ? errNear : errFar) = std::max(xi*d < 6.5 ? errNear : errFar, e);
        }
        INFO("xi " << xi << ": max error within xi r 6.5 " << errNear << ", beyond " << errFar);
        CHECK(errNear < 1e-11);
        CHECK(errFar < 1e-14);

        // At r = 0: 4 xi/sqrt(pi)/(8 pi eta)
        const vector f(0.3, -1, 0.7);
        const vector uExact = 4*xi/std::sqrt(pi)/(8*pi*0.8)*f;
        CHECK(mag(G.regularisedVelocity(vector::zero, f) - uExact) < 1e-12*mag(uExact));
    }
}


TEST_CASE("screenedStokeslet: tabulated screening function against the closed form", "[kernels]")
{
    // The spreading's weight g_alpha within the cut-off, relative to g(0)
    for (const scalar alpha : {0.5, 1.0, 2.0})
    {
        const screenedStokeslet G(1.0, alpha, 3*alpha);
        const scalar g0 = G.screening(0);
        double err = 0;
        for (int k = 0; k <= 20000; ++k)
        {
            const scalar r = G.cutoff()*k/20000.0;
            err = std::max(err, std::abs(G.screeningWithinCutoff(r*r) - G.screening(r*r))/g0);
        }
        INFO("alpha " << alpha << ": max error " << err << " of g(0)");
        CHECK(err < 2e-13);
        CHECK(g0 == Approx(2.5*alpha*alpha*alpha/std::pow(pi, 1.5)).epsilon(1e-14));
    }
}


TEST_CASE("screenedForcing: the gathered forcing equals the scatter of every source", "[kernels]")
{
    // rho_g at targets (inside the sources' cloud, near its edge, at the
    // cut-off's distance and beyond it) against the direct sum of
    // f_i g_alpha(|x - x_i|) over every source within the cut-off (the
    // closed form of g): the same to the table's error (1e-11 of g(0));
    // a target beyond the reach of every source gets exactly zero
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-1, 1);
    const screenedStokeslet G(1.0, 1.0, 3.0);
    const label nSources = 3000;
    pointField x(nSources);
    vectorField f(nSources);
    forAll(x, i)
    {
        x[i] = point(4*u(gen), 4*u(gen), 2*u(gen));
        f[i] = vector(u(gen), u(gen), u(gen));
    }
    const pointBins bins(x, 0.5*G.cutoff());
    const screenedForcing forcing(G, bins, f);
    double worst = 0, scale = 0;
    label nonZero = 0;
    for (int k = 0; k < 300; ++k)
    {
        const point y(9*u(gen), 9*u(gen), 7*u(gen));
        vector direct(Zero);
        forAll(x, i)
        {
            const scalar r2 = magSqr(y - x[i]);
            if (r2 < sqr(G.cutoff()))
            {
                direct += G.screening(r2)*f[i];
            }
        }
        const vector gathered(forcing(y));
        worst = std::max(worst, double(mag(gathered - direct)));
        scale = std::max(scale, double(mag(direct)));
        nonZero += (magSqr(direct) > 0);
    }
    INFO("max |gathered - direct| " << worst << " of " << scale << ", "
         << nonZero << " of 300 targets within reach");
    CHECK(nonZero > 100);
    CHECK(nonZero < 300);
    CHECK(worst < 1e-10*scale);
    CHECK(mag(forcing(point(20, 0, 0))) == 0);
}


TEST_CASE("regularisedPairSum: the symmetric pair sum equals the direct sum", "[kernels]")
{
    // 400 targets in a unit-radius shell (a membrane's spacing and beyond
    // 6.5/xi) and three fixed sources that are not targets
    const screenedStokeslet G(1.0, 1.0, 4.0);
    std::mt19937 rng(5);
    std::normal_distribution<double> n01(0, 1);
    const label nTargets = 400, nSources = 403;
    pointField y(nSources);
    vectorField f(nSources);
    forAll(y, i)
    {
        const vector d(n01(rng), n01(rng), n01(rng));
        y[i] = (i < nTargets ? 1.0 : 1.5)*d/mag(d);
        f[i] = vector(n01(rng), n01(rng), n01(rng));
    }
    const vectorField pair(regularisedPairSum(G, y, f, nTargets));
    CHECK(pair.size() == nTargets);

    double err = 0, size = 0;
    for (label i = 0; i < nTargets; ++i)
    {
        vector one(Zero);
        forAll(y, j)
        {
            one += G.regularised(y[i] - y[j]) & f[j];
        }
        err = std::max(err, double(mag(pair[i] - one)));
        size = std::max(size, double(mag(one)));
    }
    INFO("max difference " << err << " of " << size);
    CHECK(size > 0);
    CHECK(err < 1e-11*size);

    // Split by a mask (the ranks' capsules): the parts sum to the whole
    boolList even(nTargets), odd(nTargets);
    forAll(even, i)
    {
        even[i] = (i/50) % 2 == 0;
        odd[i] = !even[i];
    }
    const vectorField a(regularisedPairSum(G, y, f, nTargets, even));
    const vectorField b(regularisedPairSum(G, y, f, nTargets, odd));
    double errSplit = 0, errPart = 0;
    forAll(pair, i)
    {
        errSplit = std::max(errSplit, double(mag(a[i] + b[i] - pair[i])));
        errPart = std::max(errPart, double(mag(a[i] - pair[i])));
    }
    INFO("split: " << errSplit << ", one part alone off by " << errPart);
    CHECK(errSplit < 1e-13*size);
    CHECK(errPart > 1e-3*size);
}


// ************************************************************************* //
