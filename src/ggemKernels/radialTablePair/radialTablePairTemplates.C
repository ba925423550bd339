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

#include "error.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class FunctionA, class FunctionB>
Foam::radialTablePair::radialTablePair
(
    const FunctionA& a,
    const FunctionB& b,
    const scalar rMax,
    const label nIntervals
)
:
    n_(nIntervals),
    h_(rMax/max(nIntervals, label(1))),
    invH_(1/h_),
    ab_(2*(nIntervals + 4))
{
    if (nIntervals < 2 || !(rMax > 0))
    {
        FatalErrorInFunction
            << "need at least 2 intervals and rMax > 0, got " << nIntervals
            << " and " << rMax << exit(FatalError);
    }
    for (label k = 0; k < nIntervals + 4; ++k)
    {
        // Node i = k - 1; the node below 0 from evenness
        const scalar r = std::abs(scalar(k - 1))*h_;
        ab_[2*k] = a(r);
        ab_[2*k + 1] = b(r);
    }
}


// ************************************************************************* //
