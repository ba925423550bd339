/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Class
    Foam::sphericalHarmonicSeries

Description
    A spherical-harmonic series of degree < L evaluated at one point
    (theta, phi) off the transform's grid, with its first and second
    derivatives:

    \f[
        f(\theta, \phi) = \sum_{n < L} \sum_{m = 0}^{n}
            \bar{P}_n^m(\cos\theta)\,(a_{nm}\cos m\phi + b_{nm}\sin m\phi),
    \f]

    the coefficients in sphericalHarmonicTransform's layout and
    normalisation (so that at a grid point it equals the synthesis).  Used
    where a surface is needed between its grid points: the closest point of
    a membrane to a nearby point (surfaceProjection).  Cost O(L^2) per
    point; the colatitude is kept 1e-7 off the poles, where the chart is
    singular.

SourceFiles
    sphericalHarmonicSeries.C

\*---------------------------------------------------------------------------*/

#ifndef sphericalHarmonicSeries_H
#define sphericalHarmonicSeries_H

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class sphericalHarmonicSeries Declaration
\*---------------------------------------------------------------------------*/

class sphericalHarmonicSeries
{
public:

    // Static Member Functions

        //- Values f and the first and second derivatives in theta (T)
        //  and phi (P) (null: not wanted) of nFields series of degree < L
        //  (coefficient stride L^2) at (theta, phi)
        static void evaluate
        (
            const double* coeffs,
            const int L,
            const int nFields,
            const double theta,
            const double phi,
            double* f,
            double* fT = nullptr,
            double* fP = nullptr,
            double* fTT = nullptr,
            double* fTP = nullptr,
            double* fPP = nullptr
        );

        //- The L^2 basis functions of degree < L at (theta, phi), in the
        //  coefficients' layout: Y[k] is the series of the unit
        //  coefficient k there.  Cost O(L^2)
        static void basis
        (
            const int L,
            const double theta,
            const double phi,
            double* Y
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
