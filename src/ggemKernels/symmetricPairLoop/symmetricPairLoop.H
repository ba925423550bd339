/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Description
    The vector loop over the pairs of one target with a run of points,
    each pair once, for a kernel K = A(r) I + B(r) r r read from a
    radialTablePair and zero beyond a cut-off r_c:

    \f[
        a \mathrel{+}= \sum_s K(x - y_s) \cdot f_s,
        \qquad u_s \mathrel{+}= K(x - y_s) \cdot f
    \f]

    with the points, their forces and the other halves u_s by component.
    Used by localPairSum (G_l over the cell list) and by the local
    operators' sums over a membrane's own points (extrapolatedRegularisedSum),
    compiled for AVX2 and the baseline (pairLoopClones.H).

\*---------------------------------------------------------------------------*/

#ifndef symmetricPairLoop_H
#define symmetricPairLoop_H

#include "radialTablePair.H"
#include "pairLoopClones.H"
#include "vector.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Pointers to the components of a run of points: positions, forces and
//  the pairs' other halves
struct pairComponents
{
    const double *px, *py, *pz, *fx, *fy, *fz;
    double *ux, *uy, *uz;
};


// K = A I + B r r at |r|^2 = r2, zero beyond the cut-off (rc2 its square:
// a mask, not a branch, the table read within its range; ab, n, invH the
// table's nodes, intervals and inverse spacing); returns 1 within the
// cut-off, else 0
static inline double maskedRadial
(
    const double r2,
    const double rc2,
    const double* ab, const label n, const double invH,
    double& A,
    double& B
)
{
    const double inside = (r2 < rc2);
    radialTablePair::interpolate
    (
        ab, n, invH, std::sqrt(r2 < rc2 ? r2 : rc2), A, B
    );
    A *= inside;
    B *= inside;
    return inside;
}


// The pairs of the target at x (force f) with the m points of a run: a +=
// K(r).f_s, and K(r).f to the points' u_s; returns the number within the
// cut-off (rc2 its square)
GGEM_PAIR_LOOP_CLONES
static double addSymmetricPairs
(
    const label m,
    const pairComponents& c,
    const point& x,
    const vector& f,
    const double rc2,
    const double* ab, const label n, const double invH,
    double a[3]
)
{
    const double x0 = x.x(), y0 = x.y(), z0 = x.z();
    const double fix = f.x(), fiy = f.y(), fiz = f.z();
    const double *px = c.px, *py = c.py, *pz = c.pz;
    const double *fx = c.fx, *fy = c.fy, *fz = c.fz;
    double *ux = c.ux, *uy = c.uy, *uz = c.uz;
    double ax = 0, ay = 0, az = 0, count = 0;
    #pragma omp simd reduction(+:ax, ay, az, count)
    for (label s = 0; s < m; ++s)
    {
        const double rx = x0 - px[s], ry = y0 - py[s], rz = z0 - pz[s];
        double A, B;
        count += maskedRadial
        (
            rx*rx + ry*ry + rz*rz, rc2, ab, n, invH, A, B
        );
        const double bj = B*(rx*fx[s] + ry*fy[s] + rz*fz[s]);
        ax += A*fx[s] + bj*rx;
        ay += A*fy[s] + bj*ry;
        az += A*fz[s] + bj*rz;
        const double bi = B*(rx*fix + ry*fiy + rz*fiz);
        ux[s] += A*fix + bi*rx;
        uy[s] += A*fiy + bi*ry;
        uz[s] += A*fiz + bi*rz;
    }
    a[0] += ax;
    a[1] += ay;
    a[2] += az;
    return count;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
