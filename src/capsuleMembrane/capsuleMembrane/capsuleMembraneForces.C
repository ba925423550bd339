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
    The force density of the membrane (membraneLaw tensions, bending) and
    its strain energy.

\*---------------------------------------------------------------------------*/

#include "capsuleMembrane.H"
#include "capsuleMembraneGrid.H"

#include <map>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using Foam::scalar;
    using Foam::symmTensor;
    using Foam::vector;
    using Foam::membraneGrid::getSymm;
    using Foam::membraneGrid::getVector;
    using Foam::membraneGrid::putSymm;
    using Foam::membraneGrid::putVector;

    // T = t11 a1 a1 + t12 (a1 a2 + a2 a1) + t22 a2 a2
    symmTensor tangentialTensor
    (
        const scalar t11,
        const scalar t12,
        const scalar t22,
        const vector& a1,
        const vector& a2
    )
    {
        return symmTensor
        (
            t11*a1.x()*a1.x() + 2*t12*a1.x()*a2.x() + t22*a2.x()*a2.x(),
            t11*a1.x()*a1.y() + t12*(a1.x()*a2.y() + a2.x()*a1.y()) + t22*a2.x()*a2.y(),
            t11*a1.x()*a1.z() + t12*(a1.x()*a2.z() + a2.x()*a1.z()) + t22*a2.x()*a2.z(),
            t11*a1.y()*a1.y() + 2*t12*a1.y()*a2.y() + t22*a2.y()*a2.y(),
            t11*a1.y()*a1.z() + t12*(a1.y()*a2.z() + a2.y()*a1.z()) + t22*a2.y()*a2.z(),
            t11*a1.z()*a1.z() + 2*t12*a1.z()*a2.z() + t22*a2.z()*a2.z()
        );
    }

}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::capsuleMembrane::evaluateForces
(
    const bool elastic,
    const bool bending,
    vectorField& pointForces,
    vectorField& forceDensity,
    diagnostics& diag,
    surfaceFields& fields
) const
{
    const sphericalHarmonicTransform& F = *fine_;
    const int np = F.nPoints();
    const int nc = M_*M_;

    const surfaceGeometry geo(F, coeffs_.data(), N_, true);
    const std::vector<referencePoint>& ref = reference();

    const bool withBending = bending && EB_ > 0;
    const int nS = withBending ? 13 : 6;

    // Cartesian tension (fields 0-5) and bending moment (6-11) tensors, and
    // the tension's antisymmetric part (12, below)
    std::vector<double> S(nS*np), Sc(nS*nc), ST(nS*np), SP(nS*np);

    diag = diagnostics();
    diag.maxTension = -GREAT;
    diag.minTension = GREAT;
    diag.maxDilation = -GREAT;
    diag.minDilation = GREAT;

    fields.force.resize(np);
    fields.T1.resize(np);
    fields.T2.resize(np);
    fields.dilation.resize(np);
    fields.meanCurvature.resize(np);
    fields.normal.resize(np);

    for (int p = 0; p < np; ++p)
    {
        const surfaceGeometry::point& g = geo[p];
        const referencePoint& r = ref[p];

        // Invariants and the Cauchy tension of eq. (9)
        const scalar I1 = r.Gu11*g.g11 + 2*r.Gu12*g.g12 + r.Gu22*g.g22 - 2;
        const scalar I2 = g.det/r.det - 1;

        scalar c1 = 0, c2 = 0;
        if (elastic)
        {
            law_->tension(I1, I2, c1, c2);
        }
        const scalar t11 = c1*r.Gu11 + c2*g.gu11;
        const scalar t12 = c1*r.Gu12 + c2*g.gu12;
        const scalar t22 = c1*r.Gu22 + c2*g.gu22;

        const symmTensor T(tangentialTensor(t11, t12, t22, g.a1, g.a2));
        putSymm(S.data(), np, p, T);

        // Principal tensions: eigenvalues of T in an orthonormal tangent
        // frame (e1, e2), free of cancellation when they are equal
        const vector e1 = g.a1/mag(g.a1);
        const vector e2 = g.n ^ e1;
        const scalar T11 = e1 & (T & e1);
        const scalar T12 = e1 & (T & e2);
        const scalar T22 = e2 & (T & e2);
        const scalar halfTr = 0.5*(T11 + T22);
        const scalar disc = std::sqrt(0.25*sqr(T11 - T22) + sqr(T12));

        fields.T1[p] = halfTr + disc;
        fields.T2[p] = halfTr - disc;
        fields.dilation[p] = std::sqrt(I2 + 1);
        fields.meanCurvature[p] = g.meanCurvature();
        fields.normal[p] = g.n;

        diag.maxTension = max(diag.maxTension, fields.T1[p]);
        diag.minTension = min(diag.minTension, fields.T2[p]);
        diag.maxDilation = max(diag.maxDilation, fields.dilation[p]);
        diag.minDilation = min(diag.minDilation, fields.dilation[p]);

        if (withBending)
        {
            // M^a_b = -E_B (b^a_b - B^a_b), raised with the current metric
            const scalar M11 = -EB_*(g.bMixed(1, 1) - r.B11);
            const scalar M12 = -EB_*(g.bMixed(1, 2) - r.B12);
            const scalar M21 = -EB_*(g.bMixed(2, 1) - r.B21);
            const scalar M22 = -EB_*(g.bMixed(2, 2) - r.B22);

            const scalar Mu11 = M11*g.gu11 + M12*g.gu12;
            const scalar Mu12 = M11*g.gu12 + M12*g.gu22;
            const scalar Mu21 = M21*g.gu11 + M22*g.gu12;
            const scalar Mu22 = M21*g.gu12 + M22*g.gu22;

            const scalar Ms12 = 0.5*(Mu12 + Mu21);
            putSymm
            (
                S.data() + 6*np, np, p,
                tangentialTensor(Mu11, Ms12, Mu22, g.a1, g.a2)
            );

            // The balance of moments about the normal makes the tension
            // non-symmetric where M and the curvature b do not commute (a
            // reference other than a sphere): tau_skew = -skew(M.b), the
            // tangential s (e1 e2 - e2 e1), whose divergence is n ^ grad_s s
            // (docs/membrane.md); without it the load carries a torque.
            // With t^ag = M^ab b_b^g: s = -(t^12 - t^21) (a1 ^ a2).n/2
            const scalar t12 = Mu11*g.bMixed(2, 1) + Ms12*g.bMixed(2, 2);
            const scalar t21 = Ms12*g.bMixed(1, 1) + Mu22*g.bMixed(1, 2);
            S[12*np + p] = -0.5*(t12 - t21)*((g.a1 ^ g.a2) & g.n);
        }
    }

    // Surface divergences: a^1 . d/dtheta + a^2 . d/dphi
    F.analyse(S.data(), Sc.data(), nS);
    sphericalHarmonicTransform::derivatives d;
    d.fT = ST.data();
    d.fP = SP.data();
    F.synthesise(Sc.data(), d, nS);

    std::vector<vector> force(np);
    std::vector<double> Q;
    if (withBending)
    {
        Q.resize(3*np);
    }

    for (int p = 0; p < np; ++p)
    {
        const surfaceGeometry::point& g = geo[p];

        force[p] =
            (g.c1 & getSymm(ST.data(), np, p))
          + (g.c2 & getSymm(SP.data(), np, p));

        if (withBending)
        {
            // Transverse shear q = P . div_s(M), eq. (10)
            const vector divM =
                (g.c1 & getSymm(ST.data() + 6*np, np, p))
              + (g.c2 & getSymm(SP.data() + 6*np, np, p));
            putVector(Q.data(), np, p, divM - (divM & g.n)*g.n);

            const vector gradSkew =
                ST[12*np + p]*g.c1 + SP[12*np + p]*g.c2;
            force[p] += g.n ^ gradSkew;
        }
    }

    if (withBending)
    {
        std::vector<double> Qc(3*nc), QT(3*np), QP(3*np);
        F.analyse(Q.data(), Qc.data(), 3);
        sphericalHarmonicTransform::derivatives dq;
        dq.fT = QT.data();
        dq.fP = QP.data();
        F.synthesise(Qc.data(), dq, 3);

        for (int p = 0; p < np; ++p)
        {
            const surfaceGeometry::point& g = geo[p];
            const vector q = getVector(Q.data(), np, p);

            // div_s(q n) = (div_s q) n + Q^l d_l n, d_l n = -b^m_l a_m
            const scalar divq =
                (g.c1 & getVector(QT.data(), np, p))
              + (g.c2 & getVector(QP.data(), np, p));
            const vector dn1 = -(g.bMixed(1, 1)*g.a1 + g.bMixed(2, 1)*g.a2);
            const vector dn2 = -(g.bMixed(1, 2)*g.a1 + g.bMixed(2, 2)*g.a2);

            force[p] += divq*g.n + (g.c1 & q)*dn1 + (g.c2 & q)*dn2;
        }
    }

    // Truncate F J to degree < N and evaluate it at the membrane points
    std::vector<double> G(3*np), Gc(3*nc);
    for (int p = 0; p < np; ++p)
    {
        fields.force[p] = force[p];
        putVector(G.data(), np, p, force[p]*geo[p].J);
    }
    F.analyse(G.data(), Gc.data(), 3);

    std::vector<double> Gn(3*N_*N_);
    for (int f = 0; f < 3; ++f)
    {
        std::copy
        (
            Gc.begin() + f*nc,
            Gc.begin() + f*nc + N_*N_,
            Gn.begin() + f*N_*N_
        );
    }

    const sphericalHarmonicTransform& C = *coarse_;
    const int npc = C.nPoints();
    std::vector<double> Gp(3*npc);
    C.synthesise(Gn.data(), Gp.data(), 3);

    const areaElements& coarseElems = coarseElements();

    pointForces.setSize(npc);
    forceDensity.setSize(npc);
    for (int i = 0; i < C.nLat(); ++i)
    {
        const scalar w = C.weight(i);
        for (int j = 0; j < C.nLon(); ++j)
        {
            const int p = i*C.nLon() + j;
            const vector FJ = getVector(Gp.data(), npc, p);
            pointForces[p] = w*FJ;
            forceDensity[p] = FJ/coarseElems.J[p];
            diag.maxForceDensity = max(diag.maxForceDensity, mag(forceDensity[p]));
        }
    }
}


void Foam::capsuleMembrane::computeForces
(
    const bool elastic,
    const bool bending
)
{
    surfaceFields fields;
    evaluateForces
    (
        elastic, bending, pointForces_, forceDensity_, diag_, fields
    );
    fieldsElastic_ = elastic;
    fieldsBending_ = bending;
}


void Foam::capsuleMembrane::setForces
(
    const UList<vector>& pointForces,
    const UList<vector>& forceDensity,
    const diagnostics& diag,
    const bool elastic,
    const bool bending
)
{
    if
    (
        pointForces.size() != nPoints()
     || forceDensity.size() != nPoints()
    )
    {
        FatalErrorInFunction
            << "forces at " << pointForces.size() << " and "
            << forceDensity.size() << " points for a membrane of "
            << nPoints() << " points" << abort(FatalError);
    }
    pointForces_ = pointForces;
    forceDensity_ = forceDensity;
    diag_ = diag;
    fieldsElastic_ = elastic;
    fieldsBending_ = bending;
}


Foam::capsuleMembrane::surfaceFields
Foam::capsuleMembrane::fineFields() const
{
    vectorField F, f;
    diagnostics d;
    surfaceFields fields;
    evaluateForces(fieldsElastic_, fieldsBending_, F, f, d, fields);
    return fields;
}


Foam::scalar Foam::capsuleMembrane::strainEnergy() const
{
    if (!strainEnergyValid_)
    {
        strainEnergy_ = strainEnergy(geometry());
        strainEnergyValid_ = true;
    }
    return strainEnergy_;
}


Foam::scalar Foam::capsuleMembrane::strainEnergy
(
    const surfaceGeometry& geo
) const
{
    const std::vector<referencePoint>& ref = reference();
    scalar E = 0;
    for (label p = 0; p < geo.size(); ++p)
    {
        const surfaceGeometry::point& g = geo[p];
        const referencePoint& r = ref[p];
        const scalar I1 = r.Gu11*g.g11 + 2*r.Gu12*g.g12 + r.Gu22*g.g22 - 2;
        const scalar I2 = g.det/r.det - 1;
        E += (g.w/g.J)*r.J*law_->W(I1, I2);
    }
    return E;
}


void Foam::capsuleMembrane::addPointForces(const vectorField& F)
{
    const scalarField& w = coarseElements().w;
    forAll(F, p)
    {
        pointForces_[p] += F[p];
        forceDensity_[p] += F[p]/w[p];
    }
}


// ************************************************************************* //
