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
    Foam::stepTimings

Group
    grpCapsuleCloud

Description
    Wall-clock seconds spent in each part of the capsules' work, summed
    over the run (the difference of two gives one step's profile).

\*---------------------------------------------------------------------------*/

#ifndef stepTimings_H
#define stepTimings_H

#include "scalar.H"
#include "clockValue.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class stepTimings Declaration
\*---------------------------------------------------------------------------*/

struct stepTimings
{
    scalar membrane = 0;        //!< force density of the membranes
    scalar local = 0;           //!< local sums at the membrane points
    scalar spreading = 0;       //!< rho_g at the cell centres
    scalar wall = 0;            //!< u_l at the boundary faces
    scalar interpolation = 0;   //!< u_g at the membrane points
    scalar output = 0;          //!< state, U + u_l
    scalar checks = 0;          //!< the stability checks of each step
    scalar contrast = 0;        //!< the viscosity contrast's equation
    scalar move = 0;            //!< the membranes moved by u (step 3)

    //- Seconds since a clock value, and restart it
    static scalar lap(clockValue& c)
    {
        const scalar s = c.elapsed();
        c.update();
        return s;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
