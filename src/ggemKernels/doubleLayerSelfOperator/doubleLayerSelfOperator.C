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

#include "doubleLayerSelfOperator.H"
#include "doubleLayerPotential.H"
#include "pairLoopClones.H"

// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

// The pair loops: GGEM_PAIR_LOOP_CLONES (AVX2 where the processor has it)

namespace Foam
{

// s_ij for one target's sources, and M_i's six components
GGEM_PAIR_LOOP_CLONES
static void keepTargetPairs
(
    const label nS,
    const double x0, const double y0, const double z0,
    const double* sx, const double* sy, const double* sz,
    const double* nx, const double* ny, const double* nz,
    float* si,
    double m[6]
)
{
    double mxx = 0, mxy = 0, mxz = 0, myy = 0, myz = 0, mzz = 0;
    #pragma omp simd reduction(+:mxx, mxy, mxz, myy, myz, mzz)
    for (label j = 0; j < nS; ++j)
    {
        // s of doubleLayerPotential::blockScale; a coincident pair
        // contributes nothing (arithmetic, not a branch, so that the loop
        // vectorises: s of |r|^2 + 1, times 0)
        const double rx = sx[j] - x0, ry = sy[j] - y0, rz = sz[j] - z0;
        const double r2 = rx*rx + ry*ry + rz*rz;
        const double apart = (r2 > 1e-24);
        const double d2 = r2 + (1 - apart);
        const double s = apart*doubleLayerPotential::blockScale
        (
            rx*nx[j] + ry*ny[j] + rz*nz[j], d2
        );
        mxx += s*rx*rx;
        mxy += s*rx*ry;
        mxz += s*rx*rz;
        myy += s*ry*ry;
        myz += s*ry*rz;
        mzz += s*rz*rz;
        si[j] = float(s);
    }
    m[0] = mxx; m[1] = mxy; m[2] = mxz; m[3] = myy; m[4] = myz; m[5] = mzz;
}


// sum_j s_ij r_ij (r_ij . q_j) for one target
GGEM_PAIR_LOOP_CLONES
static void sumTargetPairs
(
    const label nS,
    const double x0, const double y0, const double z0,
    const double* sx, const double* sy, const double* sz,
    const double* qx, const double* qy, const double* qz,
    const float* si,
    double a[3]
)
{
    double ax = 0, ay = 0, az = 0;
    #pragma omp simd reduction(+:ax, ay, az)
    for (label j = 0; j < nS; ++j)
    {
        const double rx = sx[j] - x0, ry = sy[j] - y0, rz = sz[j] - z0;
        const double t = si[j]*(rx*qx[j] + ry*qy[j] + rz*qz[j]);
        ax += t*rx;
        ay += t*ry;
        az += t*rz;
    }
    a[0] = ax; a[1] = ay; a[2] = az;
}

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::doubleLayerSelfOperator::doubleLayerSelfOperator()
:
    nTargets_(0),
    nSources_(0),
    s_(),
    targets_(),
    sources_(),
    M_()
{}


Foam::doubleLayerSelfOperator::doubleLayerSelfOperator
(
    const UList<point>& targets,
    const UList<point>& sources,
    const UList<vector>& nw
)
:
    doubleLayerSelfOperator()
{
    update(targets, sources, nw);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::doubleLayerSelfOperator::update
(
    const UList<point>& targets,
    const UList<point>& sources,
    const UList<vector>& nw
)
{
    nTargets_ = targets.size();
    nSources_ = sources.size();
    // The storage of the last geometry is reused: every entry is written
    s_.resize(std::size_t(nTargets_)*std::size_t(nSources_));
    M_.setSize(nTargets_);
    targets_ = targets;

    // The sources by component, so that the pairs of a target vectorise
    const label nS = nSources_;
    sources_.resize(3*std::size_t(nS));
    std::vector<double> normals(3*std::size_t(nS));
    double* sx = sources_.data();
    double* sy = sx + nS;
    double* sz = sy + nS;
    double* nx = normals.data();
    double* ny = nx + nS;
    double* nz = ny + nS;
    for (label j = 0; j < nS; ++j)
    {
        sx[j] = sources[j].x();
        sy[j] = sources[j].y();
        sz[j] = sources[j].z();
        nx[j] = nw[j].x();
        ny[j] = nw[j].y();
        nz[j] = nw[j].z();
    }

    forAll(targets, i)
    {
        double m[6];
        keepTargetPairs
        (
            nS, targets[i].x(), targets[i].y(), targets[i].z(),
            sx, sy, sz, nx, ny, nz,
            s_.data() + std::size_t(i)*std::size_t(nS), m
        );
        M_[i] = symmTensor(m[0], m[1], m[2], m[3], m[4], m[5]);
    }
}


void Foam::doubleLayerSelfOperator::byComponent
(
    const UList<vector>& q,
    std::vector<double>& qc
) const
{
    const label nS = nSources_;
    qc.resize(3*std::size_t(nS));
    for (label j = 0; j < nS; ++j)
    {
        qc[j] = q[j].x();
        qc[nS + j] = q[j].y();
        qc[2*nS + j] = q[j].z();
    }
}


Foam::vector Foam::doubleLayerSelfOperator::apply
(
    const label i,
    const double* qc,
    const vector& q0
) const
{
    const label nS = nSources_;
    const double* qx = qc;
    const double* qy = qx + nS;
    const double* qz = qy + nS;
    const double* sx = sources_.data();
    const double* sy = sx + nS;
    const double* sz = sy + nS;
    double a[3];
    sumTargetPairs
    (
        nS, targets_[i].x(), targets_[i].y(), targets_[i].z(),
        sx, sy, sz, qx, qy, qz,
        s_.data() + std::size_t(i)*std::size_t(nS), a
    );
    return vector(a[0], a[1], a[2]) - (M_[i] & q0) - q0;
}


Foam::vector Foam::doubleLayerSelfOperator::apply
(
    const label i,
    const UList<vector>& q,
    const vector& q0
) const
{
    std::vector<double> qc;
    byComponent(q, qc);
    return apply(i, qc.data(), q0);
}


void Foam::doubleLayerSelfOperator::addApplied
(
    const UList<vector>& q,
    const UList<vector>& q0,
    const scalar c,
    UList<vector>& v
) const
{
    std::vector<double> qc;
    byComponent(q, qc);
    for (label i = 0; i < nTargets_; ++i)
    {
        v[i] += c*apply(i, qc.data(), q0[i]);
    }
}


// ************************************************************************* //
