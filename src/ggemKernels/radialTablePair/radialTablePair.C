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

#include "radialTablePair.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::radialTablePair::radialTablePair()
:
    n_(0),
    h_(0),
    invH_(0),
    ab_()
{}


Foam::radialTablePair::radialTablePair
(
    const radialTable& a,
    const radialTable& b
)
:
    n_(a.size()),
    h_(a.spacing()),
    invH_(1/a.spacing()),
    ab_(2*a.nodes().size())
{
    if (b.size() != a.size() || b.spacing() != a.spacing() || n_ < 2)
    {
        FatalErrorInFunction
            << "need two tables on the same nodes (at least 2 intervals), got "
            << a.size() << " intervals of " << a.spacing() << " and "
            << b.size() << " of " << b.spacing() << exit(FatalError);
    }
    const scalarList& fa = a.nodes();
    const scalarList& fb = b.nodes();
    forAll(fa, k)
    {
        ab_[2*k] = fa[k];
        ab_[2*k + 1] = fb[k];
    }
}


// ************************************************************************* //
