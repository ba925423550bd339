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

inline Foam::label Foam::radialTable::interval
(
    const scalar r,
    const label n,
    const scalar invH,
    scalar& t
)
{
    const scalar s = r*invH;
    label i = label(s);
    if (i > n - 1)
    {
        i = n - 1;
    }
    t = s - i;
    return i;
}


inline Foam::scalar Foam::radialTable::cubic
(
    const scalar t,
    const scalar y0,
    const scalar y1,
    const scalar y2,
    const scalar y3
)
{
    const scalar tp = t + 1, tm = t - 1, tm2 = t - 2;
    return
        (
            (y3*tp*t*tm - y0*t*tm*tm2)*(1.0/6.0)
          + (y1*tp*tm*tm2 - y2*tp*t*tm2)*0.5
        );
}


inline Foam::scalar Foam::radialTable::interpolate
(
    const scalar* f,
    const label n,
    const scalar invH,
    const scalar r
)
{
    scalar t;
    const label i = interval(r, n, invH, t);

    // f[i .. i + 3]: nodes i - 1 .. i + 2 (indexed from f, not through a
    // pointer to f[i]: GCC vectorises the loads as gathers only so)
    return cubic(t, f[i], f[i + 1], f[i + 2], f[i + 3]);
}


inline Foam::scalar Foam::radialTable::operator()(const scalar r) const
{
    return interpolate(f_.cdata(), n_, invH_, r);
}


// ************************************************************************* //
