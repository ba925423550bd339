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
    Foam::restartedGMRES

Group
    grpGgemKernels

Description
    Matrix-free restarted GMRES (Saad & Schultz 1986) for A x = b, A given
    by its action: the solver of the second-kind boundary-integral equation
    of a viscosity contrast, whose operator is never assembled.  Arnoldi
    with modified Gram-Schmidt, the least-squares problem by Givens
    rotations; the initial guess is the caller's x (warm start).  The
    tolerance is on the residual relative to |b|.

    Plain numerical kernel: std::vector only, no mesh.

SourceFiles
    restartedGMRES.C

\*---------------------------------------------------------------------------*/

#ifndef restartedGMRES_H
#define restartedGMRES_H

#include <functional>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class restartedGMRES Declaration
\*---------------------------------------------------------------------------*/

class restartedGMRES
{
public:

    //- y = A x
    typedef std::function
    <
        void(const std::vector<double>& x, std::vector<double>& y)
    > operatorType;

    //- What a solve did
    struct result
    {
        int iterations = 0;         //!< operator applications
        double residual = 0;        //!< |b - A x|/|b| at the end
        bool converged = false;
    };


private:

    // Private Data

        double tolerance_;
        int maxIterations_;
        int restart_;


public:

    // Constructors

        restartedGMRES
        (
            const double tolerance,
            const int maxIterations,
            const int restart = 30
        );


    // Member Functions

        //- Solve A x = b from the x given
        result solve
        (
            const operatorType& A,
            const std::vector<double>& b,
            std::vector<double>& x
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
