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

template<class Function>
Foam::radialTable::radialTable
(
    const Function& f,
    const scalar rMax,
    const label nIntervals,
    const bool even
)
:
    n_(nIntervals),
    h_(rMax/max(nIntervals, label(1))),
    invH_(1/h_),
    f_(nIntervals + 4)
{
    if (nIntervals < 2 || !(rMax > 0))
    {
        FatalErrorInFunction
            << "need at least 2 intervals and rMax > 0, got " << nIntervals
            << " and " << rMax << exit(FatalError);
    }
    forAll(f_, k)
    {
        // Node i = k - 1; the node below 0 from evenness, or f's own
        const scalar r = scalar(k - 1)*h_;
        f_[k] = f(even ? std::abs(r) : r);
    }
}


// ************************************************************************* //
