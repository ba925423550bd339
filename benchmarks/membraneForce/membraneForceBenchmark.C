/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Application
    ggemMembraneForceBenchmark

Description
    Wall-clock time of one full membrane force evaluation (geometry,
    tension, bending, load, truncation and synthesis at the membrane points)
    for N = 12, 16, 24, 32 with M = 2N and 3N, on one core, with and
    without bending.  Then the closest-point search of the near-surface
    correction (surfaceProjection) on the same deformed membrane for
    N = 12 - 32: the time of its set-up and of a query from a target near
    the surface, with the Newton steps per query.  Prints the tables and
    writes CSV to the file given as the first argument (default
    membraneForce.csv) and to closestPoint.csv beside it.

\*---------------------------------------------------------------------------*/

#include "capsuleMembrane.H"
#include "neoHookean.H"
#include "sphere.H"
#include "ellipsoid.H"
#include "surfaceProjection.H"

#include <chrono>
#include <cstdio>
#include <fstream>

using namespace Foam;

int main(int argc, char* argv[])
{
    const std::string csvPath = (argc > 1 ? argv[1] : "membraneForce.csv");
    std::ofstream csv(csvPath);
    csv << "N,M,points,bending,msPerEvaluation,evaluations\n";

    std::printf("%4s %4s %7s %8s %14s\n", "N", "M", "points", "bending", "ms/evaluation");

    const membraneLaws::neoHookean law(1);
    const referenceShapes::sphere ref(1);
    const referenceShapes::ellipsoid deformed(vector(1.4, 0.85, 0.85));

    for (const label N : {12, 16, 24, 32})
    {
        for (const label factor : {2, 3})
        {
            const label M = factor*N;
            for (const scalar EB : {0.0, 0.01})
            {
                capsuleMembrane cm(N, M, law, EB, ref, Zero);
                const capsuleMembrane shaped(N, M, law, EB, deformed, Zero);
                cm.setCoefficients(shaped.coefficients());

                cm.computeForces();     // warm-up: plans and work arrays

                using clock = std::chrono::steady_clock;
                int n = 0;
                const auto start = clock::now();
                double elapsed = 0;
                while (elapsed < 0.5 || n < 5)
                {
                    cm.computeForces();
                    ++n;
                    elapsed = std::chrono::duration<double>(clock::now() - start).count();
                }
                const double ms = 1e3*elapsed/n;

                std::printf("%4d %4d %7d %8s %14.3f\n", N, M, cm.nPoints(),
                            EB > 0 ? "yes" : "no", ms);
                csv << N << ',' << M << ',' << cm.nPoints() << ','
                    << (EB > 0 ? "yes" : "no") << ',' << ms << ',' << n << '\n';
            }
        }
    }

    // The closest-point search of the near-surface correction on the
    // deformed membrane: its set-up (the turned chart) and a query from a
    // target at h = 0.02 - 0.5 along the normal of a point between the grid
    // points, with the Newton steps it took
    const std::string closestPath =
        csvPath.substr(0, csvPath.find_last_of('/') + 1) + "closestPoint.csv";
    std::ofstream csvClosest(closestPath);
    csvClosest << "N,points,usPerSetUp,usPerQuery,stepsPerQuery\n";
    std::printf
    (
        "\nThe closest-point search (surfaceProjection), ellipsoid "
        "1.4 x 0.85 x 0.85\n%4s %7s %12s %12s %10s\n", "N", "points",
        "us/set-up", "us/query", "steps"
    );
    for (const label N : {12, 16, 24, 32})
    {
        capsuleMembrane cm(N, 2*N, law, 0, ref, Zero);
        const capsuleMembrane shaped(N, 2*N, law, 0, deformed, Zero);
        cm.setCoefficients(shaped.coefficients());
        const vectorField density(cm.points());
        const capsuleMembrane::areaElements& e = cm.coarseElements();

        using clock = std::chrono::steady_clock;
        auto setUp = [&]()
        {
            return surfaceProjection
            (
                cm.coarseTransform(), cm.coefficients(), e.n, density
            );
        };
        setUp();                // warm-up: the turned chart's map
        int n = 0;
        auto start = clock::now();
        double elapsed = 0;
        while (elapsed < 0.5 || n < 5)
        {
            setUp();
            ++n;
            elapsed =
                std::chrono::duration<double>(clock::now() - start).count();
        }
        const double usSetUp = 1e6*elapsed/n;

        const surfaceProjection S(setUp());
        const pointField x(cm.points());
        const label np = x.size();
        label queries = 0, steps = 0;
        start = clock::now();
        elapsed = 0;
        while (elapsed < 0.5 || queries < 1000)
        {
            for (label p = 0; p < np; ++p)
            {
                // Between the point and its neighbour in the list, off the
                // surface along the mean normal
                const label q = (p + 1) % np;
                const scalar h = 0.02 + 0.48*((p*7919) % 100)/99.0;
                const vector nm = e.n[p] + e.n[q];
                steps +=
                    S.nearest(0.5*(x[p] + x[q]) + h*nm/mag(nm), 1).iterations;
                ++queries;
            }
            elapsed =
                std::chrono::duration<double>(clock::now() - start).count();
        }
        const double usQuery = 1e6*elapsed/queries;
        const double stepsPerQuery = double(steps)/queries;
        std::printf
        (
            "%4d %7d %12.1f %12.2f %10.2f\n", N, cm.nPoints(), usSetUp,
            usQuery, stepsPerQuery
        );
        csvClosest << N << ',' << cm.nPoints() << ',' << usSetUp << ','
            << usQuery << ',' << stepsPerQuery << '\n';
    }

    std::printf("\nCSV: %s, %s\n", csvPath.c_str(), closestPath.c_str());
    return 0;
}


// ************************************************************************* //
