/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: the membrane time schemes (run-time selected
  by timeScheme) against the exact solution of a linear relaxation, and
  the capsule's volume correction of a velocity
\*---------------------------------------------------------------------------*/

#include "catch2/catch.hpp"
#include "membraneTimeScheme.H"
#include "capsule.H"
#include "sphere.H"
#include "neoHookean.H"

#include <cmath>

using namespace Foam;

namespace
{
    // Integrate dx/dt = -lambda x (x in R^3 at two points) to t = 1 in n
    // steps of smoothly varying length, t_k = s + 0.3 s (1 - s) with
    // s = k/n (steps from 1.3/n down to 0.7/n); the error at t = 1
    // against exp(-lambda t)
    double relaxationError(const membraneTimeScheme& scheme, const int n)
    {
        const scalar lambda = 2;
        pointField x(2, point(1, -0.5, 0.25));
        vectorField u0;
        bool first = true;
        scalar t = 0, dt0 = 0;
        const auto time = [n](const int k)
        {
            const scalar s = scalar(k)/n;
            return s + 0.3*s*(1 - s);
        };
        for (int k = 0; k < n; ++k)
        {
            const scalar dt = time(k + 1) - time(k);
            const vectorField u(-lambda*x);
            x = scheme.advance(x, u, first ? nullptr : &u0, dt, dt0);
            u0 = u;
            dt0 = dt;
            first = false;
            t += dt;
        }
        const point exact = point(1, -0.5, 0.25)*std::exp(-lambda*t);
        return mag(x[1] - exact);
    }
}


TEST_CASE("membraneTimeScheme: Euler first, AB2 second order on variable steps", "[timeScheme]")
{
    for (const word name : {"Euler", "AB2"})
    {
        dictionary d;
        d.add("timeScheme", name);
        const autoPtr<membraneTimeScheme> scheme(membraneTimeScheme::New(d));
        REQUIRE(scheme->type() == name);

        const double e1 = relaxationError(*scheme, 40);
        const double e2 = relaxationError(*scheme, 80);
        const double e3 = relaxationError(*scheme, 160);
        const double order = std::log2(e2/e3);
        INFO(name << ": errors " << e1 << ", " << e2 << ", " << e3 << ", order " << order);
        CHECK(std::abs(std::log2(e1/e2) - scheme->order()) < 0.15);
        CHECK(std::abs(order - scheme->order()) < 0.1);
    }
}


TEST_CASE("membraneTimeScheme: an unknown name is a fatal error naming the keyword", "[timeScheme]")
{
    dictionary d;
    d.add("timeScheme", "RK4");
    FatalIOError.throwExceptions();
    std::string message;
    try
    {
        membraneTimeScheme::New(d);
    }
    catch (const Foam::IOerror& e)
    {
        message = e.message();
    }
    FatalIOError.dontThrowExceptions();
    INFO(message);
    CHECK(message.find("timeScheme") != std::string::npos);
    CHECK(message.find("RK4") != std::string::npos);
}


TEST_CASE("capsule: the flux correction removes exactly the velocity's volume flux", "[timeScheme]")
{
    const referenceShapes::sphere shape(1.0);
    const membraneLaws::neoHookean law(1.0);
    capsule c
    (
        "c0",
        autoPtr<capsuleMembrane>
        (
            new capsuleMembrane(12, 24, law, 0, shape, point(0.1, 0, 0))
        )
    );
    const surfaceGeometry& g = c.membrane().coarseGeometry();
    const scalar V0 = c.targetVolume();
    CHECK(std::abs(V0 - 4*M_PI/3) < 1e-10);

    // A uniform expansion u = 0.3 (x - c) carries the flux 0.9 V0; a
    // translation none
    const pointField x(c.membrane().points());
    vectorField u(0.3*(x - point(0.1, 0, 0)) + vector(1, 2, 3));
    c.setVelocity(vectorField(u), capsule::volumeCorrectionType::none);
    CHECK(std::abs(c.volumeFlux() - 0.9) < 1e-10);
    CHECK(mag(c.velocity()[5] - u[5]) == 0);

    c.setVelocity(vectorField(u), capsule::volumeCorrectionType::flux);
    scalar Q = 0;
    forAll(c.velocity(), p)
    {
        Q += g[p].w*(c.velocity()[p] & g[p].n);
    }
    CHECK(std::abs(c.volumeFlux() - 0.9) < 1e-10);   // before the correction
    CHECK(std::abs(Q) < 1e-12);
    // On a sphere the flux's mean normal part is the whole expansion
    scalar err = 0;
    forAll(x, p)
    {
        err = max(err, mag(c.velocity()[p] - vector(1, 2, 3)));
    }
    CHECK(err < 1e-10);
}
