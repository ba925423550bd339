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
    c8_(1/(8*pi*eta))
{
    if (eta <= 0 || alpha <= 0 || xi <= alpha || cutoffFactor <= 0)
    {
        FatalErrorInFunction
            << "need eta > 0, alpha > 0, xi > alpha and a positive cut-off;"
            << " got eta " << eta << ", alpha " << alpha << ", xi " << xi
            << ", cut-off " << cutoffFactor << "/alpha" << exit(FatalError);
    }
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


Foam::vector Foam::screenedStokeslet::localVelocity
(
    const vector& r,
    const vector& f
) const
{
    const scalar r2 = magSqr(r);
    if (r2 >= cutoff_*cutoff_)
    {
        return Zero;
    }
    const scalar mr = std::sqrt(r2);
    scalar Ax, Bx, Aa, Ba;
    radial(xi_, mr, Ax, Bx);
    radial(alpha_, mr, Aa, Ba);
    const scalar A = c8_*(Ax - Aa);
    if (mr < VSMALL)
    {
        return A*f;
    }
    return A*f + (c8_*(Bx - Ba)/r2*(r & f))*r;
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
    const scalar r2 = magSqr(r);
    const scalar mr = std::sqrt(r2);
    scalar A, B;
    radial(xi_, mr, A, B);
    if (mr < VSMALL)
    {
        return c8_*A*f;
    }
    return c8_*(A*f + (B/r2*(r & f))*r);
}


Foam::symmTensor Foam::screenedStokeslet::stokeslet(const vector& r) const
{
    const scalar mr = mag(r);
    return c8_*(symmTensor::I/mr + sqr(r)/(mr*mr*mr));
}


// ************************************************************************* //
