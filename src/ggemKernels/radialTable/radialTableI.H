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

inline Foam::scalar Foam::radialTable::operator()(const scalar r) const
{
    const scalar s = r*invH_;
    label i = label(s);
    if (i > n_ - 1)
    {
        i = n_ - 1;
    }
    const scalar t = s - i;
    const scalar* y = f_.cdata() + i;   // y[0..3]: nodes i - 1 .. i + 2

    const scalar tp = t + 1, tm = t - 1, tm2 = t - 2;
    return
        (
            (y[3]*tp*t*tm - y[0]*t*tm*tm2)*(1.0/6.0)
          + (y[1]*tp*tm*tm2 - y[2]*tp*t*tm2)*0.5
        );
}


// ************************************************************************* //
