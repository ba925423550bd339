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

#include "doubleLayerPotential.H"
#include "mathematicalConstants.H"
#include "pairLoopClones.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

namespace Foam
{

// offSurface's one pass over the layer (c: 9 n values by component) for the
// target x0: sum (q.r) s r, M = sum s r r and the smallest |r|^2; returns
// the first point at that distance (n if none is found)
GGEM_PAIR_LOOP_CLONES
static label offSurfaceSums
(
    const label n,
    const double* c,
    const double x0, const double y0, const double z0,
    double v[3],
    double M[6]
)
{
    const double* px = c;
    const double* py = px + n;
    const double* pz = py + n;
    const double* nx = pz + n;
    const double* ny = nx + n;
    const double* nz = ny + n;
    const double* qx = nz + n;
    const double* qy = qx + n;
    const double* qz = qy + n;
    double vx = 0, vy = 0, vz = 0;
    double mxx = 0, mxy = 0, mxz = 0, myy = 0, myz = 0, mzz = 0;
    double nearest2 = VGREAT;
    #pragma omp simd reduction(+:vx, vy, vz, mxx, mxy, mxz, myy, myz, mzz) \
        reduction(min:nearest2)
    for (label j = 0; j < n; ++j)
    {
        const double rx = px[j] - x0, ry = py[j] - y0, rz = pz[j] - z0;
        const double r2 = rx*rx + ry*ry + rz*rz;
        const double s = doubleLayerPotential::blockScale
        (
            rx*nx[j] + ry*ny[j] + rz*nz[j], r2
        );
        const double t = s*(qx[j]*rx + qy[j]*ry + qz[j]*rz);
        vx += t*rx;
        vy += t*ry;
        vz += t*rz;
        mxx += s*rx*rx;
        mxy += s*rx*ry;
        mxz += s*rx*rz;
        myy += s*ry*ry;
        myz += s*ry*rz;
        mzz += s*rz*rz;
        nearest2 = std::min(nearest2, r2);
    }
    v[0] = vx; v[1] = vy; v[2] = vz;
    M[0] = mxx; M[1] = mxy; M[2] = mxz; M[3] = myy; M[4] = myz; M[5] = mzz;

    // The nearest point: the first whose |r|^2, computed as above, is the
    // smallest (a second pass, a minimum again, so that it vectorises too)
    label nearest = n;
    #pragma omp simd reduction(min:nearest)
    for (label j = 0; j < n; ++j)
    {
        const double rx = px[j] - x0, ry = py[j] - y0, rz = pz[j] - z0;
        const double r2 = rx*rx + ry*ry + rz*rz;
        nearest = std::min(nearest, r2 == nearest2 ? j : n);
    }
    return nearest;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::doubleLayerPotential::doubleLayerPotential
(
    const UList<point>& x,
    const UList<vector>& nw,
    const UList<vector>& q
)
:
    x_(x),
    nw_(nw),
    q_(q),
    byComponent_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::doubleLayerPotential::kernel
(
    const vector& r,
    const vector& q,
    const vector& nw
)
{
    const scalar r2 = magSqr(r);
    const scalar r5 = r2*r2*std::sqrt(r2);
    return (c6()*(q & r)*(r & nw)/r5)*r;
}


Foam::symmTensor Foam::doubleLayerPotential::block
(
    const vector& r,
    const vector& nw
)
{
    return blockScale(r, nw, magSqr(r))*sqr(r);
}


Foam::vector Foam::doubleLayerPotential::onSurface
(
    const point& x0,
    const vector& q0
) const
{
    // The target is a point of the surface, not (in general) a quadrature
    // point; a coincident one contributes its bounded limit, taken as zero
    vector v(Zero);
    forAll(x_, j)
    {
        const vector r(x_[j] - x0);
        const scalar r2 = magSqr(r);
        if (r2 > 1e-24)
        {
            const scalar r5 = r2*r2*std::sqrt(r2);
            v += (c6()*((q_[j] - q0) & r)*(r & nw_[j])/r5)*r;
        }
    }
    return v - q0;
}


Foam::vector Foam::doubleLayerPotential::offSurface
(
    const point& x0,
    const vector& shift
) const
{
    // One pass: the sum of q.T.n, the identity's integral M and the nearest
    // point; W = sum - q_near.M (M is 0 outside to the quadrature's error)
    const label n = x_.size();
    if (n == 0)
    {
        return Zero;
    }
    if (byComponent_.empty())
    {
        byComponent_.resize(9*std::size_t(n));
        double* c = byComponent_.data();
        for (label j = 0; j < n; ++j)
        {
            for (direction d = 0; d < 3; ++d)
            {
                c[d*n + j] = x_[j][d];
                c[(3 + d)*n + j] = nw_[j][d];
                c[(6 + d)*n + j] = q_[j][d];
            }
        }
    }
    const point y0(x0 - shift);
    double v[3], M[6];
    label nearest =
        offSurfaceSums(n, byComponent_.data(), y0.x(), y0.y(), y0.z(), v, M);
    if (nearest == n)
    {
        // Not found again: the two passes rounded |r|^2 differently (a
        // contraction in one and not the other); the scalar search
        scalar nearest2 = VGREAT;
        forAll(x_, j)
        {
            const scalar r2 = magSqr(x_[j] - y0);
            if (r2 < nearest2)
            {
                nearest2 = r2;
                nearest = j;
            }
        }
    }
    return
        vector(v[0], v[1], v[2])
      - (q_[nearest] & symmTensor(M[0], M[1], M[2], M[3], M[4], M[5]));
}


Foam::vector Foam::doubleLayerPotential::plain(const point& x0) const
{
    vector v(Zero);
    forAll(x_, j)
    {
        const vector r(x_[j] - x0);
        if (magSqr(r) > 1e-24)
        {
            v += kernel(r, q_[j], nw_[j]);
        }
    }
    return v;
}


Foam::tensor Foam::doubleLayerPotential::identityIntegral
(
    const point& x0
) const
{
    symmTensor M(Zero);
    forAll(x_, j)
    {
        const vector r(x_[j] - x0);
        if (magSqr(r) > 1e-24)
        {
            M += block(r, nw_[j]);
        }
    }
    return tensor(M);
}


// ************************************************************************* //
