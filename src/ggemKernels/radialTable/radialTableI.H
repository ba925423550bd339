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

inline Foam::scalar Foam::radialTable::interpolate
(
    const scalar* f,
    const label n,
    const scalar invH,
    const scalar r
)
{
    const scalar s = r*invH;
    label i = label(s);
    if (i > n - 1)
    {
        i = n - 1;
    }
    const scalar t = s - i;

    // f[i .. i + 3]: nodes i - 1 .. i + 2 (indexed from f, not through a
    // pointer to f[i]: GCC vectorises the loads as gathers only so)
    const scalar tp = t + 1, tm = t - 1, tm2 = t - 2;
    return
        (
            (f[i + 3]*tp*t*tm - f[i]*t*tm*tm2)*(1.0/6.0)
          + (f[i + 1]*tp*tm*tm2 - f[i + 2]*tp*t*tm2)*0.5
        );
}


inline Foam::scalar Foam::radialTable::operator()(const scalar r) const
{
    return interpolate(f_.cdata(), n_, invH_, r);
}


// ************************************************************************* //
