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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline void Foam::radialTablePair::evaluate
(
    const scalar r,
    scalar& a,
    scalar& b
) const
{
    // radialTable's interval and cubic, for the two interleaved tables
    scalar t;
    const label i = radialTable::interval(r, n_, invH_, t);
    const scalar* y = ab_.cdata() + 2*i;   // (a, b) of nodes i - 1 .. i + 2
    a = radialTable::cubic(t, y[0], y[2], y[4], y[6]);
    b = radialTable::cubic(t, y[1], y[3], y[5], y[7]);
}


// ************************************************************************* //
