/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "surfaceProjection.H"
#include "sphericalHarmonicSeries.H"
#include "mathematicalConstants.H"

#include <map>

// * * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    // The turned chart: s = Q s', Q taking z' to x (90 degrees about y)
    void toTurned(const double t, const double p, double& tt, double& pt)
    {
        const double sx = std::sin(t)*std::cos(p);
        const double sy = std::sin(t)*std::sin(p);
        const double sz = std::cos(t);
        // s' = Q^T s = (-sz, sy, sx)
        tt = std::acos(std::max(-1.0, std::min(1.0, sx)));
        pt = std::atan2(sy, -sz);
    }

    void fromTurned(const double tt, const double pt, double& t, double& p)
    {
        const double sx = std::sin(tt)*std::cos(pt);
        const double sy = std::sin(tt)*std::sin(pt);
        const double sz = std::cos(tt);
        // s = Q s' = (sz', sy', -sx')
        t = std::acos(std::max(-1.0, std::min(1.0, -sx)));
        p = std::atan2(sy, sz);
    }

    // The turned chart's coefficients as a linear map of the grid chart's:
    // a rotation keeps each degree, so one square block per degree n over
    // the coefficients n^2 .. (n + 1)^2 - 1, block n at the offset
    // sum_{k < n} (2k + 1)^2, row-major.  Made once per transform (degree
    // and grid), degree by degree, from the basis functions of the degree
    // sampled at the turned grid and analysed (the analysis is exact at
    // degree < L, so the blocks are the whole map to round-off); a
    // surface's turned chart is then O(L^3) instead of a series evaluation
    // at each grid point, O(L^4)
    const std::vector<double>& turnedBlocks
    (
        const Foam::sphericalHarmonicTransform& sht
    )
    {
        static std::map<std::vector<int>, std::vector<double>> cache;
        const int L = sht.L();
        const std::vector<int> key{L, sht.nLat(), sht.nLon()};
        auto it = cache.find(key);
        if (it != cache.end())
        {
            return it->second;
        }

        const int nc = L*L, np = sht.nPoints();
        std::vector<double>& blocks = cache[key];
        std::vector<double> Y, grid, turned;
        for (int n = 0; n < L; ++n)
        {
            const int first = n*n, size = 2*n + 1;
            Y.resize((n + 1)*(n + 1));
            grid.resize(size_t(size)*np);
            for (int i = 0; i < sht.nLat(); ++i)
            {
                for (int j = 0; j < sht.nLon(); ++j)
                {
                    double t, ph;
                    fromTurned(sht.theta()[i], sht.phi()[j], t, ph);
                    Foam::sphericalHarmonicSeries::basis
                    (
                        n + 1, t, ph, Y.data()
                    );
                    const int p = i*sht.nLon() + j;
                    for (int k = 0; k < size; ++k)
                    {
                        grid[size_t(k)*np + p] = Y[first + k];
                    }
                }
            }
            // Basis function first + k analysed: column k of block n
            turned.resize(size_t(size)*nc);
            sht.analyse(grid.data(), turned.data(), size);
            for (int r = 0; r < size; ++r)
            {
                for (int k = 0; k < size; ++k)
                {
                    blocks.push_back(turned[size_t(k)*nc + first + r]);
                }
            }
        }
        return blocks;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::surfaceProjection::evaluate
(
    const int chart,
    const double theta,
    const double phi,
    vector X[6]
) const
{
    double d[6][3];
    sphericalHarmonicSeries::evaluate
    (
        position_[chart].data(), L_, 3, theta, phi,
        d[0], d[1], d[2], d[3], d[4], d[5]
    );
    for (int k = 0; k < 6; ++k)
    {
        X[k] = vector(d[k][0], d[k][1], d[k][2]);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfaceProjection::surfaceProjection
(
    const sphericalHarmonicTransform& sht,
    const std::vector<double>& coeffs,
    const UList<vector>& normals,
    const UList<vector>& density
)
:
    L_(sht.L()),
    nLat_(sht.nLat()),
    nLon_(sht.nLon()),
    theta_(sht.theta()),
    phi_(sht.phi()),
    points_(sht.nPoints()),
    normals_(normals),
    centre_(Zero),
    radius_(0),
    spacing_(0)
{
    const int np = sht.nPoints();
    const int nc = L_*L_;

    // The grid's chart: the position as given, the density analysed
    std::vector<double> grid(6*np);
    position_[0].assign(coeffs.begin(), coeffs.begin() + 3*nc);
    forAll(density, p)
    {
        for (int k = 0; k < 3; ++k)
        {
            grid[k*np + p] = density[p][k];
        }
    }
    density_[0].resize(3*nc);
    sht.analyse(grid.data(), density_[0].data(), 3);

    sht.synthesise(position_[0].data(), grid.data(), 3);
    forAll(points_, p)
    {
        points_[p] = point(grid[p], grid[np + p], grid[2*np + p]);
        centre_ += points_[p];
    }
    centre_ /= np;
    forAll(points_, p)
    {
        radius_ = max(radius_, mag(points_[p] - centre_));
    }
    for (int i = 0; i < nLat_; ++i)
    {
        for (int j = 0; j < nLon_; ++j)
        {
            const label p = i*nLon_ + j;
            const label east = i*nLon_ + (j + 1) % nLon_;
            spacing_ = max(spacing_, mag(points_[east] - points_[p]));
            if (i + 1 < nLat_)
            {
                spacing_ =
                    max(spacing_, mag(points_[p + nLon_] - points_[p]));
            }
        }
    }

    // The turned chart: each degree's block of the rotation applied to
    // each field of both
    const std::vector<double>& blocks = turnedBlocks(sht);
    for (const bool density : {false, true})
    {
        const std::vector<double>& from =
            density ? density_[0] : position_[0];
        std::vector<double>& to = density ? density_[1] : position_[1];
        to.assign(3*nc, 0);
        for (int k = 0; k < 3; ++k)
        {
            const double* a = from.data() + k*nc;
            double* b = to.data() + k*nc;
            const double* block = blocks.data();
            for (int n = 0; n < L_; ++n)
            {
                const int first = n*n, size = 2*n + 1;
                for (int r = 0; r < size; ++r)
                {
                    double sum = 0;
                    for (int c = 0; c < size; ++c)
                    {
                        sum += block[r*size + c]*a[first + c];
                    }
                    b[first + r] = sum;
                }
                block += size*size;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::surfaceProjection::foot Foam::surfaceProjection::nearest
(
    const point& x,
    const scalar within
) const
{
    using constant::mathematical::pi;

    // Start from the nearest grid point, in the chart whose poles are far
    label start = 0;
    scalar d2 = GREAT;
    forAll(points_, p)
    {
        const scalar s = magSqr(x - points_[p]);
        if (s < d2)
        {
            d2 = s;
            start = p;
        }
    }
    if (std::sqrt(d2) > within + spacing_)
    {
        foot out;
        out.y = points_[start];
        out.n = normals_[start];
        out.density = Zero;
        out.distance = std::sqrt(d2);
        out.converged = false;
        out.iterations = 0;
        return out;
    }

    double theta = theta_[start/nLon_];
    double phi = phi_[start % nLon_];
    int chart = 0;
    if (std::abs(std::cos(theta)) > std::sqrt(0.5))
    {
        chart = 1;
        toTurned(theta_[start/nLon_], phi_[start % nLon_], theta, phi);
    }

    const scalar tolerance = 1e-9*radius_;
    vector X[6];
    bool converged = false;
    evaluate(chart, theta, phi, X);
    label iter = 0;
    for (; iter < 50 && !converged; ++iter)
    {
        const vector r = x - X[0];
        const vector& aT = X[1];
        const vector& aP = X[2];
        const scalar b1 = aT & r, b2 = aP & r;

        // Newton's matrix, or Gauss-Newton's where it is not positive
        scalar H11 = (aT & aT) - (r & X[3]);
        scalar H12 = (aT & aP) - (r & X[4]);
        scalar H22 = (aP & aP) - (r & X[5]);
        if (H11 <= 0 || H11*H22 - H12*H12 <= 0)
        {
            H11 = aT & aT;
            H12 = aT & aP;
            H22 = aP & aP;
        }
        const scalar det = H11*H22 - H12*H12;
        if (det <= VSMALL)
        {
            break;
        }
        scalar dT = (H22*b1 - H12*b2)/det;
        scalar dP = (H11*b2 - H12*b1)/det;

        // A step no longer than the grid spacing
        const scalar len = mag(aT*dT + aP*dP);
        if (len > spacing_)
        {
            dT *= spacing_/len;
            dP *= spacing_/len;
        }
        theta += dT;
        phi += dP;

        // The chart continued across a pole
        if (theta < 0)
        {
            theta = -theta;
            phi += pi;
        }
        else if (theta > pi)
        {
            theta = 2*pi - theta;
            phi += pi;
        }
        evaluate(chart, theta, phi, X);
        converged = len < tolerance;
    }

    foot out;
    out.y = X[0];
    out.n = X[1] ^ X[2];
    const scalar magN = mag(out.n);
    out.n = (magN > VSMALL ? out.n/magN : normals_[start]);
    if ((out.n & normals_[start]) < 0)
    {
        out.n = -out.n;
    }
    double d[3];
    sphericalHarmonicSeries::evaluate
    (
        density_[chart].data(), L_, 3, theta, phi, d
    );
    out.density = vector(d[0], d[1], d[2]);
    out.distance = mag(x - X[0]);
    out.converged = converged;
    out.iterations = iter;
    return out;
}


// ************************************************************************* //
