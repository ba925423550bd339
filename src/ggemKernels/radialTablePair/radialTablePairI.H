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
    const scalar s = r*invH_;
    label i = label(s);
    if (i > n_ - 1)
    {
        i = n_ - 1;
    }
    const scalar t = s - i;
    const scalar* y = ab_.cdata() + 2*i;   // (a, b) of nodes i - 1 .. i + 2

    // The Lagrange weights of the nodes -1, 0, 1, 2 (radialTable's)
    const scalar tp = t + 1, tm = t - 1, tm2 = t - 2;
    const scalar w0 = -t*tm*tm2*(1.0/6.0);
    const scalar w1 = tp*tm*tm2*0.5;
    const scalar w2 = -tp*t*tm2*0.5;
    const scalar w3 = tp*t*tm*(1.0/6.0);
    a = (w3*y[6] + w0*y[0]) + (w1*y[2] + w2*y[4]);
    b = (w3*y[7] + w0*y[1]) + (w1*y[3] + w2*y[5]);
}


// ************************************************************************* //
