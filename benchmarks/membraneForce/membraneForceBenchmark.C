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
    without bending.  Prints a table and writes CSV to the file given as the
    first argument (default membraneForce.csv).

\*---------------------------------------------------------------------------*/

#include "capsuleMembrane.H"
#include "neoHookean.H"
#include "sphere.H"
#include "ellipsoid.H"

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

    std::printf("\nCSV: %s\n", csvPath.c_str());
    return 0;
}


// ************************************************************************* //
