/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::membraneGrid

Description
    Vectors and symmetric tensors of a grid field stored component-major in
    a batch of np-point grids (the layout of sphericalHarmonicTransform's
    batched transforms): component k of point p at k*np + p.

\*---------------------------------------------------------------------------*/

#ifndef capsuleMembraneGrid_H
#define capsuleMembraneGrid_H

#include "vector.H"
#include "symmTensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneGrid
{

inline void putSymm(double* S, const int np, const int p, const symmTensor& T)
{
    for (int k = 0; k < 6; ++k)
    {
        S[k*np + p] = T[k];
    }
}


inline symmTensor getSymm(const double* S, const int np, const int p)
{
    return symmTensor
    (
        S[p], S[np + p], S[2*np + p], S[3*np + p], S[4*np + p], S[5*np + p]
    );
}


inline vector getVector(const double* V, const int np, const int p)
{
    return vector(V[p], V[np + p], V[2*np + p]);
}


inline void putVector(double* V, const int np, const int p, const vector& v)
{
    V[p] = v.x();
    V[np + p] = v.y();
    V[2*np + p] = v.z();
}

} // End namespace membraneGrid
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
