/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: the capsules' ranks by place, levelled onto the
  ranks' own loads (levelledOwners): its stopping bound, the boundary items
  moved first, and few changes from one step to the next
\*---------------------------------------------------------------------------*/

#include "catch2/catch.hpp"
#include "levelledOwners.H"

#include <random>

using namespace Foam;

namespace
{
    // Items along x in [0, P), rank r's box [r, r + 1]
    struct itemLine
    {
        List<point> x;
        labelList preferred;
        scalarList work;
        List<boundBox> boxes;
    };

    itemLine makeLine(const label P, const label n, std::mt19937& gen)
    {
        std::uniform_real_distribution<double> u01(0, 1), uw(1, 3);
        itemLine l;
        l.x.setSize(n);
        l.preferred.setSize(n);
        l.work.setSize(n);
        for (label i = 0; i < n; ++i)
        {
            l.x[i] = point(P*u01(gen), u01(gen), u01(gen));
            l.preferred[i] = min(label(l.x[i].x()), P - 1);
            l.work[i] = uw(gen);
        }
        l.boxes.setSize(P);
        forAll(l.boxes, r)
        {
            l.boxes[r] = boundBox(point(r, 0, 0), point(r + 1, 1, 1));
        }
        return l;
    }

    scalarList loads
    (
        const scalarUList& w,
        const labelUList& owner,
        const scalarUList& base
    )
    {
        scalarList L(base);
        forAll(w, i)
        {
            REQUIRE(owner[i] >= 0);
            REQUIRE(owner[i] < base.size());
            L[owner[i]] += w[i];
        }
        return L;
    }
}


TEST_CASE("levelledOwners: the loads within an item, the boundary items moved", "[balance]")
{
    std::mt19937 gen(17);
    for (const label P : {2, 3, 5})
    {
        const itemLine l(makeLine(P, 200, gen));
        // Rank 0 already loaded with a fifth of the items' work
        scalarList base(P, Zero);
        base[0] = 0.2*sum(l.work);
        const labelList owner
        (
            levelledOwners(l.preferred, l.work, l.x, l.boxes, base)
        );
        const scalarList L(loads(l.work, owner, base));
        const scalar spread = max(L) - min(L);
        INFO("P " << P << ": loads from " << min(L) << " to " << max(L));
        CHECK(spread <= max(l.work)*(1 + 1e-12));
        // Without the levelling rank 0 was far the heaviest
        const scalarList L0(loads(l.work, l.preferred, base));
        CHECK(max(L0) - min(L0) > 10*max(l.work));

        // On two ranks rank 0's items moved to rank 1, those nearest rank
        // 1's box (the largest x) first; of rank 1's at most the last
        // overshoot's back
        if (P == 2)
        {
            label back = 0;
            scalar lowestMoved = GREAT, highestKept = -GREAT;
            forAll(owner, i)
            {
                if (l.preferred[i] == 0)
                {
                    if (owner[i] == 1)
                    {
                        lowestMoved = min(lowestMoved, l.x[i].x());
                    }
                    else
                    {
                        highestKept = max(highestKept, l.x[i].x());
                    }
                }
                else
                {
                    back += (owner[i] == 0);
                }
            }
            CHECK(back <= 2);
            CHECK(lowestMoved < GREAT);
            // (the last moves take a lighter item farther in when the
            // nearest is heavier than the excess)
            label keptBeyond = 0, moved = 0;
            forAll(owner, i)
            {
                if (l.preferred[i] == 0)
                {
                    keptBeyond +=
                        (owner[i] == 0 && l.x[i].x() > lowestMoved);
                    moved += (owner[i] == 1);
                }
            }
            INFO(moved << " moved, " << keptBeyond << " kept beyond the"
                << " lowest moved, the highest kept at " << highestKept);
            CHECK(moved > 10);
            CHECK(3*keptBeyond <= moved);
        }
    }
}


TEST_CASE("levelledOwners: balanced preferences kept, few changes from step to step", "[balance]")
{
    // Equal works split evenly by place, no own loads: nothing moves
    std::mt19937 gen(23);
    {
        itemLine l(makeLine(2, 100, gen));
        l.work = 1;
        label n0 = 0;
        for (const label r : l.preferred)
        {
            n0 += (r == 0);
        }
        scalarList base(2, Zero);
        // Even the counts out by a base load of the difference
        base[0] = (100 - n0) - n0 > 0 ? (100 - n0) - n0 : 0;
        base[1] = n0 - (100 - n0) > 0 ? n0 - (100 - n0) : 0;
        const labelList owner
        (
            levelledOwners(l.preferred, l.work, l.x, l.boxes, base)
        );
        CHECK(owner == l.preferred);
    }

    // The next step: works changed by 2% at random, the own loads by 1%:
    // a few items change rank (the longest-first split this replaced, on
    // the same data, changed 93 of the 200)
    const itemLine l(makeLine(2, 200, gen));
    scalarList base({50, 0});
    const labelList a(levelledOwners(l.preferred, l.work, l.x, l.boxes, base));
    std::uniform_real_distribution<double> u(-1, 1);
    scalarList w2(l.work);
    for (scalar& w : w2)
    {
        w *= 1 + 0.02*u(gen);
    }
    const scalarList base2({50.5, 0});
    const labelList b(levelledOwners(l.preferred, w2, l.x, l.boxes, base2));
    label changed = 0, onRank1 = 0;
    forAll(a, i)
    {
        changed += (a[i] != b[i]);
        onRank1 += (a[i] == 1);
    }
    INFO(changed << " of 200 changed; " << onRank1 << " on rank 1");
    CHECK(changed <= 10);
    // (and the levelling did move items: rank 0 started 50 heavier)
    label preferred1 = 0;
    for (const label r : l.preferred)
    {
        preferred1 += (r == 1);
    }
    CHECK(onRank1 > preferred1);
}
