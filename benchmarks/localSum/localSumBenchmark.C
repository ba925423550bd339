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
    ggemLocalSumBenchmark

Description
    Wall-clock time of the local sum of the suspension scene (localPairSum:
    u_i = sum_j G_l(x_i - y_j).f_j over the sources within the cut-off,
    periodic images included) against the number of capsules, on one core.
    The box of suspensionShear (L x 8 x L, periodic in x and z, alpha 1,
    cut-off 4, xi 3) holds capsules of 288 points (spheres of radius 1,
    N 12) at volume fraction 0.1, at random centres; their images within
    the cut-off of the box are sources.  Prints, for each L, the points, the
    kernel evaluations, the time per sum (the fastest of at least five)
    and per evaluation, and the
    largest difference from the one-sided sum (each target summing every
    source, G_l(r).f_j for every pair: the reference the symmetric sum must
    equal to round-off).  Then the spreading of the same sources at the
    cell centres of the scene's mesh (spacing 1/2, screenedForcing, g_alpha
    from its table against r^2) beside the loop it replaced (the table
    against r, a square root per source), both against the closed form of
    g_alpha.  Writes CSV to the file given as the first argument (default
    localSum.csv); the box lengths L may follow it.

\*---------------------------------------------------------------------------*/

#include "localPairSum.H"
#include "screenedForcing.H"
#include "pairLoopClones.H"
#include "mathematicalConstants.H"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <cstdlib>
#include <string>
#include <vector>

using namespace Foam;

// The scalar pair sum that localPairSum replaced (f095f7c and before): the
// pairs of each target one at a time from the bins' neighbours, from the
// lower point index; timed beside it, repetition by repetition
static tmp<vectorField> scalarPairSum
(
    const screenedStokeslet& G,
    const pointBins& bins,
    const UList<vector>& sourceForces,
    const labelUList& origin,
    const UList<point>& x
)
{
    const label nPoints = x.size();
    tmp<vectorField> tu(new vectorField(nPoints, Zero));
    vectorField& u = tu.ref();
    forAll(x, s)
    {
        const label i = origin[s];
        const vector& fi = sourceForces[s];
        vector ui(Zero);
        bins.forNeighbours
        (
            x[s],
            G.cutoff(),
            [&](const label j, const vector& r, const scalar r2)
            {
                const label k = origin[j];
                if (k == i || k >= nPoints)
                {
                    ui += G.localVelocity(r, sourceForces[j]);
                }
                else if (k > i)
                {
                    G.addLocalPair(r, r2, sourceForces[j], fi, ui, u[k]);
                }
            }
        );
        u[i] += ui;
    }
    return tu;
}


// The spreading's loop as it was before 2026-12-22 (screenedForcing with
// g_alpha tabulated against r: a square root per source); timed beside
// screenedForcing, repetition by repetition
GGEM_PAIR_LOOP_CLONES
static void addScreenedRunAgainstR
(
    const label m,
    const double* px, const double* py, const double* pz,
    const double* fx, const double* fy, const double* fz,
    const double x0, const double y0, const double z0,
    const double rc2,
    const double* g, const label n, const double invH,
    double a[3]
)
{
    double ax = 0, ay = 0, az = 0;
    #pragma omp simd reduction(+:ax, ay, az)
    for (label s = 0; s < m; ++s)
    {
        const double rx = x0 - px[s], ry = y0 - py[s], rz = z0 - pz[s];
        const double r2 = rx*rx + ry*ry + rz*rz;
        const double inside = (r2 < rc2);
        const double w =
            inside
           *radialTable::interpolate(g, n, invH, std::sqrt(r2 < rc2 ? r2 : rc2));
        ax += w*fx[s];
        ay += w*fy[s];
        az += w*fz[s];
    }
    a[0] += ax;
    a[1] += ay;
    a[2] += az;
}


static vectorField spreadAgainstR
(
    const screenedStokeslet& G,
    const radialTable& gr,
    const pointBins& bins,
    const UList<vector>& forces,
    const UList<point>& targets
)
{
    const pointField& x = bins.sortedPoints();
    const labelList& index = bins.sortedIndex();
    const label nS = x.size();
    std::vector<double> c(6*std::size_t(nS));
    for (label s = 0; s < nS; ++s)
    {
        for (direction d = 0; d < 3; ++d)
        {
            c[d*nS + s] = x[s][d];
            c[(3 + d)*nS + s] = forces[index[s]][d];
        }
    }
    const double rc = G.cutoff();
    vectorField rho(targets.size(), Zero);
    forAll(targets, t)
    {
        double a[3] = {0, 0, 0};
        const point& y = targets[t];
        bins.forNeighbourRuns
        (
            y,
            rc,
            [&](const label first, const label last)
            {
                const double* p = c.data() + first;
                addScreenedRunAgainstR
                (
                    last - first, p, p + nS, p + 2*nS, p + 3*nS, p + 4*nS,
                    p + 5*nS, y.x(), y.y(), y.z(), rc*rc, gr.nodes().cdata(),
                    gr.size(), 1/gr.spacing(), a
                );
            }
        );
        rho[t] = vector(a[0], a[1], a[2]);
    }
    return rho;
}


int main(int argc, char* argv[])
{
    const std::string csvPath = (argc > 1 ? argv[1] : "localSum.csv");
    std::ofstream csv(csvPath);
    csv << "L,capsules,points,sources,evaluations,msPerSum,nsPerEvaluation,"
        << "msPerScalarSum,speedUp,relativeDifference,cells,msSpreading,"
        << "msSpreadingAgainstR,spreadingSpeedUp,spreadingError,"
        << "spreadingErrorAgainstR\n";
    std::printf
    (
        "%4s %9s %8s %8s %12s %10s %10s %10s %8s %12s\n", "L", "capsules",
        "points", "sources", "evaluations", "ms/sum", "ns/eval",
        "scalar ms", "speed-up", "vs one-sided"
    );
    std::vector<std::string> spreadRows;

    const scalar pi = constant::mathematical::pi;
    const screenedStokeslet G(1, 1, 3, 4);
    const scalar rc = G.cutoff();

    // The membrane points of a capsule: 288 points on the unit sphere (the
    // Gauss-Legendre grid of N 12: 12 latitudes, 24 longitudes)
    const label nTheta = 12, nPhi = 24;
    pointField sphere(nTheta*nPhi);
    for (label t = 0; t < nTheta; ++t)
    {
        const scalar theta = pi*(t + 0.5)/nTheta;
        for (label p = 0; p < nPhi; ++p)
        {
            const scalar phi = 2*pi*p/nPhi;
            sphere[t*nPhi + p] = point
            (
                std::sin(theta)*std::cos(phi),
                std::sin(theta)*std::sin(phi),
                std::cos(theta)
            );
        }
    }

    // The box lengths: the arguments after the file, else 8 16 24 32
    std::vector<label> lengths{8, 16, 24, 32};
    if (argc > 2)
    {
        lengths.clear();
        for (int a = 2; a < argc; ++a)
        {
            lengths.push_back(std::atoi(argv[a]));
        }
    }

    for (const label L : lengths)
    {
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> u01(0, 1);
        const label nCaps = label(0.1*L*8*L/(4*pi/3));
        DynamicList<point> real;
        DynamicList<vector> forces;
        for (label c = 0; c < nCaps; ++c)
        {
            const point centre(L*u01(rng), -3 + 6*u01(rng), L*u01(rng));
            for (const point& s : sphere)
            {
                real.append(centre + s);
                forces.append
                (
                    vector(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5)
                );
            }
        }
        const label nPoints = real.size();

        // The real points, then their images within the cut-off of the box
        // and of the points (some lie outside it, as a membrane across a
        // periodic side does before it is moved back)
        boundBox reach(point(0, -4, 0), point(L, 4, L));
        reach.add(boundBox(real, false));
        reach.min() -= vector::uniform(rc);
        reach.max() += vector::uniform(rc);
        DynamicList<point> sources(real);
        DynamicList<vector> sourceForces(forces);
        DynamicList<label> origin(identity(nPoints));
        for (const label sx : {0, -1, 1})
        {
            for (const label sz : {0, -1, 1})
            {
                if (sx == 0 && sz == 0)
                {
                    continue;
                }
                const vector shift(sx*L, 0, sz*L);
                for (label i = 0; i < nPoints; ++i)
                {
                    if (reach.contains(real[i] + shift))
                    {
                        sources.append(real[i] + shift);
                        sourceForces.append(forces[i]);
                        origin.append(i);
                    }
                }
            }
        }
        const pointBins bins(sources, 0.5*rc);
        const pointField x(SubList<point>(sources, nPoints));

        labelList evaluated(nPoints, 0);
        vectorField u
        (
            localPairSum(G, bins, sourceForces, origin, x, boolList(), &evaluated)
        );
        label nEval = 0;
        for (const label n : evaluated)
        {
            nEval += n;
        }

        // The fastest of the repetitions (at least 5, and 1 s), the scalar
        // sum's beside it: this machine's speed drifts by up to half
        using clock = std::chrono::steady_clock;
        int n = 0;
        double elapsed = 0, fastest = GREAT, fastestScalar = GREAT;
        vectorField uScalar;
        while (elapsed < 2 || n < 5)
        {
            auto start = clock::now();
            u = localPairSum(G, bins, sourceForces, origin, x);
            double t =
                std::chrono::duration<double>(clock::now() - start).count();
            fastest = std::min(fastest, t);
            elapsed += t;
            start = clock::now();
            uScalar = scalarPairSum(G, bins, sourceForces, origin, x);
            t = std::chrono::duration<double>(clock::now() - start).count();
            fastestScalar = std::min(fastestScalar, t);
            elapsed += t;
            ++n;
        }
        const double ms = 1e3*fastest;
        const double msScalar = 1e3*fastestScalar;

        // The one-sided sum
        double err = 0, size = 0;
        for (label i = 0; i < nPoints; ++i)
        {
            vector one(Zero);
            bins.forNeighbours
            (
                x[i], rc,
                [&](const label j, const vector& r, const scalar)
                {
                    one += G.localVelocity(r, sourceForces[j]);
                }
            );
            err = std::max(err, double(mag(u[i] - one)));
            size = std::max(size, double(mag(one)));
        }
        const double ns = 1e6*ms/nEval;
        std::printf
        (
            "%4d %9d %8d %8d %12d %10.1f %10.2f %10.1f %8.2f %12.2e\n", L,
            nCaps, nPoints, sources.size(), nEval, ms, ns, msScalar,
            msScalar/ms, err/size
        );

        // The spreading rho_g = sum_j f_j g_alpha(|y - y_j|) at the cell
        // centres of the scene's mesh (spacing a/2), from the sources' bins
        // cut in eight (ggemCoupling::update), against the loop with g
        // tabulated against r; both against the closed form of g
        const label nx = 2*L, ny = 16;
        pointField cells(nx*ny*nx);
        for (label k = 0; k < nx; ++k)
        {
            for (label j = 0; j < ny; ++j)
            {
                for (label i = 0; i < nx; ++i)
                {
                    cells[(k*ny + j)*nx + i] =
                        point(0.5*i + 0.25, -4 + 0.5*j + 0.25, 0.5*k + 0.25);
                }
            }
        }
        const pointBins spreadBins(bins, boolList(sources.size(), true), 2);
        const screenedForcing forcing(G, spreadBins, sourceForces);
        const radialTable againstR
        (
            [&G](const scalar r) { return G.screening(r*r); },
            rc,
            label(std::ceil(512*3*rc))
        );
        vectorField rho(cells.size()), rhoR;
        double fastestSpread = GREAT, fastestR = GREAT;
        elapsed = 0;
        n = 0;
        while (elapsed < 2 || n < 5)
        {
            auto start = clock::now();
            forAll(cells, t)
            {
                rho[t] = forcing(cells[t]);
            }
            double t =
                std::chrono::duration<double>(clock::now() - start).count();
            fastestSpread = std::min(fastestSpread, t);
            elapsed += t;
            start = clock::now();
            rhoR = spreadAgainstR(G, againstR, spreadBins, sourceForces, cells);
            t = std::chrono::duration<double>(clock::now() - start).count();
            fastestR = std::min(fastestR, t);
            elapsed += t;
            ++n;
        }
        double errT = 0, errR = 0, sizeRho = 0;
        forAll(cells, t)
        {
            vector exact(Zero);
            bins.forNeighbours
            (
                cells[t], rc,
                [&](const label j, const vector&, const scalar r2)
                {
                    exact += G.screening(r2)*sourceForces[j];
                }
            );
            errT = std::max(errT, double(mag(rho[t] - exact)));
            errR = std::max(errR, double(mag(rhoR[t] - exact)));
            sizeRho = std::max(sizeRho, double(mag(exact)));
        }
        char row[256];
        std::snprintf
        (
            row, sizeof(row), "%4d %8d %12.1f %12.1f %9.2f %12.2e %12.2e",
            L, cells.size(), 1e3*fastestSpread, 1e3*fastestR,
            fastestR/fastestSpread, errT/sizeRho, errR/sizeRho
        );
        spreadRows.push_back(row);

        csv << L << ',' << nCaps << ',' << nPoints << ',' << sources.size()
            << ',' << nEval << ',' << ms << ',' << ns << ',' << msScalar
            << ',' << msScalar/ms << ',' << err/size << ',' << cells.size()
            << ',' << 1e3*fastestSpread << ',' << 1e3*fastestR << ','
            << fastestR/fastestSpread << ',' << errT/sizeRho << ','
            << errR/sizeRho << '\n';
    }

    std::printf
    (
        "\nThe spreading at the cell centres (g against r^2, against r: the "
        "loop before 2026-12-22)\n%4s %8s %12s %12s %9s %12s %12s\n", "L",
        "cells", "ms", "ms against r", "speed-up", "vs exact g",
        "against r"
    );
    for (const std::string& row : spreadRows)
    {
        std::printf("%s\n", row.c_str());
    }
    std::printf("\nCSV: %s\n", csvPath.c_str());
    return 0;
}


// ************************************************************************* //
