/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: the capsules' work shared between ranks
  (balancedOwners) against Graham's bounds of the longest processing time
  first, its tie rules, and a brute-force best split
\*---------------------------------------------------------------------------*/

#include "catch2/catch.hpp"
#include "balancedOwners.H"

#include <algorithm>
#include <numeric>
#include <random>

using namespace Foam;

namespace
{
    scalar sumOf(const scalarUList& v)
    {
        return std::accumulate(v.begin(), v.end(), scalar(0));
    }

    scalar maxOf(const scalarUList& v)
    {
        return *std::max_element(v.begin(), v.end());
    }

    scalar minOf(const scalarUList& v)
    {
        return *std::min_element(v.begin(), v.end());
    }

    scalarList loads(const scalarUList& w, const labelUList& owner, const label P)
    {
        scalarList L(P, Zero);
        forAll(w, i)
        {
            REQUIRE(owner[i] >= 0);
            REQUIRE(owner[i] < P);
            L[owner[i]] += w[i];
        }
        return L;
    }
}


TEST_CASE("balancedOwners: loads within Graham's bounds", "[balance]")
{
    std::mt19937 gen(7);
    // Works like the suspension box's: a spread of a few times
    std::uniform_real_distribution<double> u(1, 4);
    for (const label P : {2, 3, 7, 16})
    {
        for (const label n : {5, 40, 189})
        {
            scalarList w(n);
            for (scalar& x : w)
            {
                x = u(gen);
            }
            const labelList owner(balancedOwners(w, P));
            const scalarList L(loads(w, owner, P));
            const scalar total = sumOf(w);
            // The best split's largest load is at least these
            const scalar lower = max(total/P, maxOf(w));
            CHECK(maxOf(L) <= (4.0/3.0 - 1.0/(3*P))*lower*(1 + 1e-12));
            // Every rank's load within the largest item of every other's
            CHECK(maxOf(L) - minOf(L) <= maxOf(w)*(1 + 1e-12));
        }
    }
}


TEST_CASE("balancedOwners: the best split of small sets", "[balance]")
{
    // Exhaustive over all 2^n splits between 2 ranks: LPT's largest load
    // within 7/6 of the best
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(0.5, 3);
    for (label trial = 0; trial < 20; ++trial)
    {
        const label n = 10;
        scalarList w(n);
        for (scalar& x : w)
        {
            x = u(gen);
        }
        scalar best = GREAT;
        for (label m = 0; m < (1 << n); ++m)
        {
            scalar a = 0, b = 0;
            for (label i = 0; i < n; ++i)
            {
                ((m >> i) & 1 ? a : b) += w[i];
            }
            best = min(best, max(a, b));
        }
        const scalarList L(loads(w, balancedOwners(w, 2), 2));
        CHECK(maxOf(L) <= 7.0/6.0*best*(1 + 1e-12));
        CHECK(maxOf(L) >= best*(1 - 1e-12));
    }
}


TEST_CASE("balancedOwners: equal works go round the ranks", "[balance]")
{
    // Equal works (zero included) give item i to rank i mod P, the rule
    // before any work is measured
    for (const scalar x : {0.0, 1.0})
    {
        const scalarList w(11, x);
        const labelList owner(balancedOwners(w, 3));
        forAll(owner, i)
        {
            CHECK(owner[i] == i % 3);
        }
    }

    // One rank: everything on it; deterministic: the same answer twice
    const scalarList w({3, 1, 4, 1, 5, 9, 2, 6});
    CHECK(balancedOwners(w, 1) == labelList(w.size(), 0));
    CHECK(balancedOwners(w, 3) == balancedOwners(w, 3));

    // The heaviest first: 9 alone against the rest is best for {9, 5, 4}
    const labelList o(balancedOwners(scalarList({4, 9, 5}), 2));
    CHECK(o[1] != o[0]);
    CHECK(o[0] == o[2]);
}


TEST_CASE("balancedOwners: items level ranks that start with loads", "[balance]")
{
    // The ranks' own work (the geometric part of the local sum) first:
    // the items go to the lighter ranks until the loads meet, and the
    // totals then differ by at most the largest item
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(1, 4);
    for (const label P : {2, 3, 7})
    {
        scalarList base(P);
        forAll(base, r)
        {
            base[r] = 12*r + u(gen);
        }
        // Enough work to fill the gaps (12 r at most 252, the items 375)
        scalarList w(150);
        for (scalar& x : w)
        {
            x = u(gen);
        }
        const labelList owner(balancedOwners(w, base));
        scalarList L(loads(w, owner, P));
        forAll(L, r)
        {
            L[r] += base[r];
        }
        CHECK(maxOf(L) - minOf(L) <= maxOf(w)*(1 + 1e-12));
        // Without the base loads the split would be another one
        const scalarList L0(loads(w, balancedOwners(w, P), P));
        scalar spread0 = -GREAT, lo = GREAT;
        forAll(L0, r)
        {
            spread0 = max(spread0, L0[r] + base[r]);
            lo = min(lo, L0[r] + base[r]);
        }
        CHECK(spread0 - lo > maxOf(w));
    }

    // A rank loaded beyond all the items' work gets none of them
    const scalarList w({1, 2, 3});
    const labelList o(balancedOwners(w, scalarList({100, 0})));
    CHECK(o == labelList(3, 1));
    // Zero base loads: the plain split
    CHECK(balancedOwners(w, scalarList(3, Zero)) == balancedOwners(w, 3));
}
