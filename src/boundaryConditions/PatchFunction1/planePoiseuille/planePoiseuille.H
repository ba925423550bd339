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
    Foam::PatchFunction1Types::planePoiseuille

Group
    grpGgemBoundaryConditions

Description
    The velocity profile of fully developed plane Poiseuille flow across a
    slit, as a PatchFunction1<vector>, for use in any boundary condition that
    takes one (uniformFixedValue, ggemVelocity):

    \f[
        \vec{u}(\vec{x}) = 6\,\bar{U}\,\xi(1 - \xi)\,\vec{e}_u,
        \qquad
        \xi = \frac{(\vec{x} - \vec{x}_{min})\cdot\vec{e}_w}{w}
    \f]

    where
    \vartable
        \bar{U}   | mean velocity over the width (a Function1 of time)
        \vec{e}_w | unit vector across the slit (widthDirection)
        w         | extent of the whole patch along e_w (all processors)
        \vec{e}_u | flow direction: flowDirection, or minus the patch normal
    \endvartable

    The profile is uniform along the third direction, as for a slit or a
    channel that is periodic spanwise.  Each face gets the average of the
    profile over its extent across the slit, so that the flow rate through
    a patch of rectangular faces is exactly \f$\bar{U}\f$ times its area.

Usage
    \table
        Property       | Description                     | Required | Default
        meanVelocity   | mean velocity (Function1 of t)  | yes      |
        widthDirection | direction across the slit       | yes      |
        flowDirection  | direction of the flow           | no  | -patch normal
    \endtable

    Example, the inlet of a channel with walls at y = 0 and y = 3:
    \verbatim
    inlet
    {
        type            uniformFixedValue;
        uniformValue
        {
            type            planePoiseuille;
            meanVelocity    1;
            widthDirection  (0 1 0);
        }
    }
    \endverbatim

SourceFiles
    planePoiseuille.C

\*---------------------------------------------------------------------------*/

#ifndef PatchFunction1Types_planePoiseuille_H
#define PatchFunction1Types_planePoiseuille_H

#include "polyPatch.H"
#include "SubField.H"
#include "PatchFunction1.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace PatchFunction1Types
{

/*---------------------------------------------------------------------------*\
                       Class planePoiseuille Declaration
\*---------------------------------------------------------------------------*/

class planePoiseuille
:
    public PatchFunction1<vector>
{
    // Private Data

        //- Mean velocity across the slit
        autoPtr<Function1<scalar>> meanVelocity_;

        //- Unit vector across the slit
        vector widthDirection_;

        //- Flow direction given by the user (zero: minus the patch normal)
        vector flowDirection_;


    // Private Member Functions

        //- Read and check the coefficients
        void readCoeffs(const dictionary& dict);

        //- The face averages of the profile shape 6 xi (1 - xi)
        tmp<scalarField> shape() const;

        //- Unit flow direction at the face centres
        tmp<vectorField> direction() const;

        //- No copy assignment
        void operator=(const planePoiseuille&) = delete;


public:

    //- Runtime type information
    TypeName("planePoiseuille");


    // Constructors

        //- Construct from entry name and dictionary
        planePoiseuille
        (
            const polyPatch& pp,
            const word& type,
            const word& entryName,
            const dictionary& dict,
            const bool faceValues = true
        );

        //- Copy construct
        explicit planePoiseuille(const planePoiseuille& rhs);

        //- Copy construct setting patch
        planePoiseuille(const planePoiseuille& rhs, const polyPatch& pp);

        //- Construct and return a clone
        virtual tmp<PatchFunction1<vector>> clone() const
        {
            return tmp<PatchFunction1<vector>>(new planePoiseuille(*this));
        }

        //- Construct and return a clone setting patch
        virtual tmp<PatchFunction1<vector>> clone(const polyPatch& pp) const
        {
            return tmp<PatchFunction1<vector>>
            (
                new planePoiseuille(*this, pp)
            );
        }


    //- Destructor
    virtual ~planePoiseuille() = default;


    // Static Member Functions

        //- Average of the profile shape 6 xi (1 - xi) over [xi0, xi1]
        static scalar faceAverage(const scalar xi0, const scalar xi1);


    // Member Functions

        //- Profile at time t
        virtual tmp<vectorField> value(const scalar t) const;

        //- Time integral of the profile
        virtual tmp<vectorField> integrate
        (
            const scalar t1,
            const scalar t2
        ) const;

        //- Constant in time when the mean velocity is
        virtual bool constant() const;

        //- Never uniform across the patch
        virtual bool uniform() const
        {
            return false;
        }

        //- Write in dictionary format
        virtual void writeData(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace PatchFunction1Types
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
