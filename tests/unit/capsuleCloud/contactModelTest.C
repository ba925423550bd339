/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: the contact models against their defining
  contact pressure, Newton's third law and the wall law
\*---------------------------------------------------------------------------*/

#include "catch2/catch.hpp"
#include "softRepulsion.H"

#include <random>

using namespace Foam;

namespace
{
    // A square patch of points at height z, spacing s, half-width L
    void plate(const scalar z, const scalar s, const scalar L, pointField& x, scalarField& w)
    {
        const label n = label(std::round(2*L/s));
        x.setSize(n*n);
        w.setSize(n*n, s*s);
        label k = 0;
        for (label i = 0; i < n; ++i)
        {
            for (label j = 0; j < n; ++j)
            {
                x[k++] = point(-L + (i + 0.5)*s, -L + (j + 0.5)*s, z);
            }
        }
    }
}


TEST_CASE("softRepulsion: two parallel surfaces at gap h push with p(h)", "[contact]")
{
    const scalar delta = 0.3, p0 = 50;
    const contactModels::softRepulsion model(delta, p0);
    CHECK(model.pressure(0) == p0);
    CHECK(model.pressure(delta) == 0);
    CHECK(std::abs(model.pressure(0.5*delta) - 0.25*p0) < 1e-12);

    for (const scalar h : {0.25*delta, 0.5*delta, 0.75*delta})
    {
        const scalar s = delta/20;
        List<pointField> x(2);
        List<scalarField> w(2);
        plate(0, s, 1.2*delta, x[0], w[0]);
        plate(h, s, 1.2*delta, x[1], w[1]);
        List<vectorField> F(2);
        F[0].setSize(x[0].size(), Zero);
        F[1].setSize(x[1].size(), Zero);
        scalarList gap(2);
        model.addMembraneForces(x, w, F, gap, boolList());

        // The point nearest the patch's centre, far from its edges
        label c = 0;
        forAll(x[0], p)
        {
            if (magSqr(x[0][p]) < magSqr(x[0][c]))
            {
                c = p;
            }
        }
        const scalar p = -F[0][c].z()/w[0][c];
        INFO("h/delta " << h/delta << ": pressure " << p << ", p(h) " << model.pressure(h));
        CHECK(std::abs(p/model.pressure(h) - 1) < 0.02);
        CHECK(std::abs(gap[0] - h) < 1e-12);
        CHECK(std::abs(F[0][c].x()) < 1e-9*p0*w[0][c]);
    }
}


TEST_CASE("softRepulsion: forces between membranes are equal and opposite", "[contact]")
{
    const contactModels::softRepulsion model(0.3, 50);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.4, 0.4), uw(0.01, 0.05);
    List<pointField> x(3);
    List<scalarField> w(3);
    List<vectorField> F(3);
    forAll(x, a)
    {
        x[a].setSize(200);
        w[a].setSize(200);
        F[a].setSize(200, Zero);
        forAll(x[a], p)
        {
            x[a][p] = point(0.3*a + u(rng), u(rng), u(rng));
            w[a][p] = uw(rng);
        }
    }
    scalarList gap(3);
    model.addMembraneForces(x, w, F, gap, boolList());
    vector total(Zero);
    scalar size = 0;
    for (const vectorField& f : F)
    {
        total += sum(f);
        size += sum(mag(f));
    }
    INFO("total " << mag(total) << " of " << size);
    CHECK(size > 0);
    CHECK(mag(total) < 1e-12*size);
}


TEST_CASE("softRepulsion: the forces on some membranes only (a rank's)", "[contact]")
{
    // Targets a subset: their forces and gaps as from the whole
    // evaluation, the others' F untouched and gap GREAT; two complementary
    // subsets add up to the whole exactly (the ranks' sum)
    const contactModels::softRepulsion model(0.3, 50);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-0.4, 0.4), uw(0.01, 0.05);
    List<pointField> x(4);
    List<scalarField> w(4);
    forAll(x, a)
    {
        x[a].setSize(150);
        w[a].setSize(150);
        forAll(x[a], p)
        {
            x[a][p] = point(0.25*a + u(rng), u(rng), u(rng));
            w[a][p] = uw(rng);
        }
    }
    const auto run = [&](const boolList& targets, List<vectorField>& F, scalarList& gap)
    {
        F.setSize(x.size());
        forAll(F, a)
        {
            F[a].setSize(x[a].size(), Zero);
        }
        gap.setSize(x.size());
        model.addMembraneForces(x, w, F, gap, targets);
    };
    List<vectorField> Fall, F0, F1;
    scalarList gAll, g0, g1;
    run(boolList(), Fall, gAll);
    const boolList even({true, false, true, false});
    boolList odd(even.size());
    forAll(odd, a)
    {
        odd[a] = !even[a];
    }
    run(even, F0, g0);
    run(odd, F1, g1);
    forAll(x, a)
    {
        const List<vectorField>& Fmine = even[a] ? F0 : F1;
        const List<vectorField>& Fother = even[a] ? F1 : F0;
        CHECK(max(mag(Fall[a])) > 0);
        CHECK(max(mag(Fmine[a] - Fall[a])) == 0);
        CHECK(max(mag(Fother[a])) == 0);
        CHECK(max(mag(F0[a] + F1[a] - Fall[a])) == 0);
        CHECK((even[a] ? g0 : g1)[a] == gAll[a]);
        CHECK((even[a] ? g1 : g0)[a] == GREAT);
    }
}


TEST_CASE("softRepulsion: a wall pushes a point within the range by w p(d)", "[contact]")
{
    const contactModels::softRepulsion model(0.3, 50);
    contactModel::wallFaces walls;
    walls.centres = pointField({point(0, 2, 0), point(0.2, 2, 0), point(5, 2, 0)});
    walls.normals = vectorField(3, vector(0, -1, 0));    // into the fluid
    walls.areas = scalarField(3, 0.04);
    List<pointField> x(1, pointField({point(0.19, 1.9, 0), point(0, 1.5, 0)}));
    List<scalarField> w(1, scalarField(2, 0.01));
    List<vectorField> F(1, vectorField(2, Zero));
    scalarList gap(1);
    model.addWallForces(x, w, walls, F, gap);
    CHECK(mag(F[0][0] - vector(0, -0.01*model.pressure(0.1), 0)) < 1e-14);
    CHECK(mag(F[0][1]) == 0);
    CHECK(std::abs(gap[0] - 0.1) < 1e-12);
}
