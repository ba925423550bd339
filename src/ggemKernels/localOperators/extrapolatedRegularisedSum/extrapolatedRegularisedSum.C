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

#include "extrapolatedRegularisedSum.H"
#include "mathematicalConstants.H"
#include "symmetricPairLoop.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace localOperators
{
    defineTypeNameAndDebug(extrapolatedRegularisedSum, 0);
    addToRunTimeSelectionTable
    (
        localOperator,
        extrapolatedRegularisedSum,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::localOperators::extrapolatedRegularisedSum::extrapolatedRegularisedSum
(
    const dictionary& dict,
    const screenedStokeslet& kernel
)
:
    correctedRegularisedSum(dict, kernel),
    xi2_(kernel.xi()/std::sqrt(2.0)),
    w2_(-1/(2*std::sqrt(2.0) - 1)),
    range_(5/xi2_),
    AB_()
{
    // w1/xi + w2/xi2 in units of 1/xi
    analyticWeight_ = (1 - w2_) + w2_*std::sqrt(2.0);

    const scalar xi = kernel.xi();
    const scalar c = w2_/(8*constant::mathematical::pi*kernel.viscosity());
    const label n = label(std::ceil(512*xi*range_));
    AB_ = radialTablePair
    (
        radialTable
        (
            [=](const scalar r)
            {
                scalar A1, B1, A2, B2;
                screenedStokeslet::radial(xi, r, A1, B1);
                screenedStokeslet::radial(xi2_, r, A2, B2);
                return c*(A2 - A1);
            },
            range_,
            n
        ),
        radialTable
        (
            [=](const scalar r)
            {
                return c*
                (
                    screenedStokeslet::radialBOverR2(xi2_, r)
                  - screenedStokeslet::radialBOverR2(xi, r)
                );
            },
            range_,
            n
        )
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar
Foam::localOperators::extrapolatedRegularisedSum::correctionMobility
(
    const scalar k
) const
{
    // The sum's mobility exp(-k^2/(4 s^2))/(4 eta k) of each width
    const scalar xi = kernel_.xi();
    const scalar sum =
        w2_*(std::exp(-k*k/(4*xi2_*xi2_)) - std::exp(-k*k/(4*xi*xi)))
       /(4*kernel_.viscosity()*k);
    return correctedRegularisedSum::correctionMobility(k) + sum;
}


void Foam::localOperators::extrapolatedRegularisedSum::correctOwnSurface
(
    const UList<point>& x,
    const UList<vector>& n,
    const UList<vector>& F,
    const UList<vector>& f,
    UList<vector>& u
) const
{
    // The difference kernel between the two widths, each pair once, in
    // the vector loop of the local sum (the points by component, each
    // point's pairs with those after it)
    const label np = x.size();
    std::vector<double> c(9*std::size_t(np), 0.0);
    for (label j = 0; j < np; ++j)
    {
        for (direction d = 0; d < 3; ++d)
        {
            c[d*np + j] = x[j][d];
            c[(3 + d)*np + j] = F[j][d];
        }
    }
    scalar A0, B0;
    AB_.evaluate(0, A0, B0);
    for (label i = 0; i < np; ++i)
    {
        double* ci = c.data() + i + 1;
        const pairComponents after
        {
            ci, ci + np, ci + 2*np, ci + 3*np, ci + 4*np, ci + 5*np,
            ci + 6*np, ci + 7*np, ci + 8*np
        };
        double a[3] = {0, 0, 0};
        addSymmetricPairs
        (
            np - i - 1, after, x[i], F[i], range_*range_, AB_.nodes(),
            AB_.size(), AB_.inverseSpacing(), a
        );
        u[i] += A0*F[i] + vector(a[0], a[1], a[2]);
    }
    const double* ux = c.data() + 6*np;
    for (label j = 0; j < np; ++j)
    {
        u[j] += vector(ux[j], ux[np + j], ux[2*np + j]);
    }

    // The analytic first-order term of the combination
    correctedRegularisedSum::correctOwnSurface(x, n, F, f, u);
}


// ************************************************************************* //
