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

#include "screenedStokeslet.H"
#include "mathematicalConstants.H"
#include "error.H"

#include <cmath>

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::screenedStokeslet::radial
(
    const scalar s,
    const scalar r,
    scalar& A,
    scalar& B
)
{
    // G_s = [(I + rr) E + (I - rr) P]/(8 pi eta) = [(E + P) I + (E - P) rr]
    const scalar P = 2*s/std::sqrt(pi)*std::exp(-s*s*r*r);
    const scalar E = (r > 0 ? std::erf(s*r)/r : 2*s/std::sqrt(pi));
    A = E + P;
    B = E - P;
}


Foam::scalar Foam::screenedStokeslet::radialBOverR2
(
    const scalar s,
    const scalar r
)
{
    const scalar x = s*r;
    if (x >= 0.5)
    {
        const scalar P = 2*s/std::sqrt(pi)*std::exp(-x*x);
        return (std::erf(x)/r - P)/(r*r);
    }
    // (E - P)/r^2 = 2 s^3/sqrt(pi) sum_{n>=1} (-1)^(n+1) x^(2n-2) 2n/((2n+1) n!)
    const scalar x2 = x*x;
    scalar term = 1;        // (-1)^(n+1) x^(2n-2)/n!
    scalar sum = 0;
    for (label n = 1; n <= 16; ++n)
    {
        term /= (n > 1 ? -scalar(n) : scalar(1));
        sum += term*2*n/(2*n + 1);
        term *= x2;
    }
    return 2*s*s*s/std::sqrt(pi)*sum;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::screenedStokeslet::screenedStokeslet
(
    const scalar eta,
    const scalar alpha,
    const scalar xi,
    const scalar cutoffFactor
)
:
    eta_(eta),
    alpha_(alpha),
    xi_(xi),
    cutoff_(cutoffFactor/alpha),
    c8_(1/(8*pi*eta)),
    local_(),
    regularisedRange_(6.5/xi),
    regularised_(),
    screeningTable_()
{
    if (eta <= 0 || alpha <= 0 || xi <= alpha || cutoffFactor <= 0)
    {
        FatalErrorInFunction
            << "need eta > 0, alpha > 0, xi > alpha and a positive cut-off;"
            << " got eta " << eta << ", alpha " << alpha << ", xi " << xi
            << ", cut-off " << cutoffFactor << "/alpha" << exit(FatalError);
    }

    // Node spacing 1/(512 xi): the cubic interpolation error of functions
    // varying on the scale 1/xi is then below 1e-11 relative (unit test)
    const label n = min(max(label(std::ceil(512*xi_*cutoff_)), label(256)), label(1 << 17));
    local_ = radialTablePair
    (
        radialTable
        (
            [this](const scalar r)
            {
                scalar Ax, Bx, Aa, Ba;
                radial(xi_, r, Ax, Bx);
                radial(alpha_, r, Aa, Ba);
                return c8_*(Ax - Aa);
            },
            cutoff_,
            n
        ),
        radialTable
        (
            [this](const scalar r)
            {
                return c8_*(radialBOverR2(xi_, r) - radialBOverR2(alpha_, r));
            },
            cutoff_,
            n
        )
    );

    // G_xi at the same node spacing out to xi r = 6.5: erf(6.5) is 1 in
    // double precision and exp(-6.5^2) 4e-19, so beyond it G_xi is the
    // Stokeslet to the last bit
    const label nReg = label(std::ceil(512*xi_*regularisedRange_));
    regularised_ = radialTablePair
    (
        radialTable
        (
            [this](const scalar r)
            {
                scalar A, B;
                radial(xi_, r, A, B);
                return c8_*A;
            },
            regularisedRange_,
            nReg
        ),
        radialTable
        (
            [this](const scalar r)
            {
                return c8_*radialBOverR2(xi_, r);
            },
            regularisedRange_,
            nReg
        )
    );

    // g_alpha against r^2 (the spreading's loop then takes no square
    // root), at the spacing 1/1024 in (alpha r)^2: the cubic's error is
    // about 0.06 (alpha^2 h)^4 = 6e-14 of g(0) (unit test), below the
    // table against r's 1e-13 (benchmarks/localSum)
    const label nScreening = min
    (
        max(label(std::ceil(1024*sqr(alpha_*cutoff_))), label(256)),
        label(1 << 17)
    );
    screeningTable_ = radialTable
    (
        [this](const scalar r2) { return screening(r2); },
        sqr(cutoff_),
        nScreening,
        false
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::screenedStokeslet::screening(const scalar r2) const
{
    const scalar a2r2 = alpha_*alpha_*r2;
    return alpha_*alpha_*alpha_/std::pow(pi, 1.5)*std::exp(-a2r2)*(2.5 - a2r2);
}


Foam::symmTensor Foam::screenedStokeslet::local(const vector& r) const
{
    const scalar mr = mag(r);
    scalar Ax, Bx, Aa, Ba;
    radial(xi_, mr, Ax, Bx);
    radial(alpha_, mr, Aa, Ba);
    const scalar A = c8_*(Ax - Aa);
    if (mr < VSMALL)
    {
        return A*symmTensor::I;
    }
    const scalar B = c8_*(Bx - Ba)/(mr*mr);
    return A*symmTensor::I + B*sqr(r);
}


Foam::symmTensor Foam::screenedStokeslet::global(const vector& r) const
{
    const scalar mr = mag(r);
    scalar A, B;
    radial(alpha_, mr, A, B);
    if (mr < VSMALL)
    {
        return c8_*A*symmTensor::I;
    }
    return c8_*(A*symmTensor::I + B/(mr*mr)*sqr(r));
}


Foam::symmTensor Foam::screenedStokeslet::regularised(const vector& r) const
{
    const scalar mr = mag(r);
    scalar A, B;
    radial(xi_, mr, A, B);
    if (mr < VSMALL)
    {
        return c8_*A*symmTensor::I;
    }
    return c8_*(A*symmTensor::I + B/(mr*mr)*sqr(r));
}


Foam::vector Foam::screenedStokeslet::regularisedVelocity
(
    const vector& r,
    const vector& f
) const
{
    scalar A, B;
    regularisedRadial(magSqr(r), A, B);
    return A*f + (B*(r & f))*r;
}


Foam::symmTensor Foam::screenedStokeslet::stokeslet(const vector& r) const
{
    const scalar mr = mag(r);
    return c8_*(symmTensor::I/mr + sqr(r)/(mr*mr*mr));
}


Foam::scalar Foam::screenedStokeslet::planeDefect(const scalar h) const
{
    // 2 int_h^inf (z - h) rho(z) dz/(2 eta), rho the layer's profile of
    // g_xi across the plane, (xi/sqrt(pi)) exp(-xi^2 z^2)(3/2 - xi^2 z^2)
    const scalar H = xi_*mag(h);
    return
        (
            std::exp(-H*H)/(2*std::sqrt(constant::mathematical::pi))
          - H*std::erfc(H)
        )/(2*eta_*xi_);
}


// ************************************************************************* //
