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
    Foam::ggemCorrectedBoundary

Group
    grpCapsuleCloud

Description
    The interface of a velocity boundary condition that takes the GGEM
    boundary correction u_g = u_wall - u_l (ggemCoupling::wallCorrection):
    the coupling computes u_l on the faces of the patches whose condition
    derives from it, and on no others.  It lets the coupling find those
    patches without knowing (or linking) the boundary-condition library.

\*---------------------------------------------------------------------------*/

#ifndef ggemCorrectedBoundary_H
#define ggemCorrectedBoundary_H

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class ggemCorrectedBoundary Declaration
\*---------------------------------------------------------------------------*/

class ggemCorrectedBoundary
{
public:

    //- Destructor
    virtual ~ggemCorrectedBoundary() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
