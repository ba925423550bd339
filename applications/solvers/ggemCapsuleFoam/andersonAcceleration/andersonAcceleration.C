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

#include "andersonAcceleration.H"
#include "scalarMatrices.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::andersonAcceleration::dot
(
    const vectorField& aU,
    const scalarField& ap,
    const vectorField& bU,
    const scalarField& bp
) const
{
    return gSum(V_*((aU & bU) + pWeight_*ap*bp));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::andersonAcceleration::andersonAcceleration
(
    const label depth,
    const fvMesh& mesh
)
:
    depth_(depth),
    fU_(),
    gU_(),
    fp_(),
    gp_(),
    dFU_(),
    dGU_(),
    dFp_(),
    dGp_(),
    pWeight_(1),
    V_(mesh.V().field())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::andersonAcceleration::reset()
{
    fU_.clear();
    gU_.clear();
    fp_.clear();
    gp_.clear();
    dFU_.clear();
    dGU_.clear();
    dFp_.clear();
    dGp_.clear();
}


void Foam::andersonAcceleration::update
(
    const vectorField& U0,
    const scalarField& p0,
    volVectorField& U,
    volScalarField& p
)
{
    const vectorField& gU = U.primitiveField();
    const scalarField& gp = p.primitiveField();
    const vectorField fU(gU - U0);
    const scalarField fp(gp - p0);

    if (!fU_.valid())
    {
        // First iteration of a solve: scale of the pressure in the norm
        const scalar Uref = max(gMax(mag(gU)()), VSMALL);
        const scalar pMean = gAverage(gp);
        const scalar pref = max(gMax(mag(gp - pMean)()), VSMALL*Uref);
        pWeight_ = sqr(Uref/pref);
    }
    else
    {
        // New differences, oldest dropped beyond the depth
        if (dFU_.size() == depth_)
        {
            for (label j = 0; j < depth_ - 1; ++j)
            {
                dFU_.set(j, dFU_.set(j + 1, nullptr));
                dGU_.set(j, dGU_.set(j + 1, nullptr));
                dFp_.set(j, dFp_.set(j + 1, nullptr));
                dGp_.set(j, dGp_.set(j + 1, nullptr));
            }
            dFU_.setSize(depth_ - 1);
            dGU_.setSize(depth_ - 1);
            dFp_.setSize(depth_ - 1);
            dGp_.setSize(depth_ - 1);
        }
        dFU_.append(new vectorField(fU - fU_()));
        dGU_.append(new vectorField(gU - gU_()));
        dFp_.append(new scalarField(fp - fp_()));
        dGp_.append(new scalarField(gp - gp_()));
    }

    fU_.reset(new vectorField(fU));
    gU_.reset(new vectorField(gU));
    fp_.reset(new scalarField(fp));
    gp_.reset(new scalarField(gp));

    const label m = dFU_.size();
    if (m == 0)
    {
        // Plain fixed-point step: x1 = G(x0), already in (U, p)
        return;
    }

    // Normal equations of min |f - DF gamma|, regularised
    scalarSquareMatrix A(m, Zero);
    scalarField b(m, Zero);
    for (label i = 0; i < m; ++i)
    {
        for (label j = i; j < m; ++j)
        {
            A(i, j) = dot(dFU_[i], dFp_[i], dFU_[j], dFp_[j]);
            A(j, i) = A(i, j);
        }
        b[i] = dot(dFU_[i], dFp_[i], fU, fp);
    }
    scalar trace = 0;
    for (label i = 0; i < m; ++i)
    {
        trace += A(i, i);
    }
    for (label i = 0; i < m; ++i)
    {
        A(i, i) += 1e-12*trace/m + VSMALL;
    }
    scalarField gamma(b);
    LUsolve(A, gamma);

    // x1 = G(x0) - DG gamma
    vectorField& Ui = U.primitiveFieldRef();
    scalarField& pi = p.primitiveFieldRef();
    for (label j = 0; j < m; ++j)
    {
        Ui -= gamma[j]*dGU_[j];
        pi -= gamma[j]*dGp_[j];
    }
    U.correctBoundaryConditions();
    p.correctBoundaryConditions();
}


// ************************************************************************* //
