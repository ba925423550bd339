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
    Foam::capsule

Group
    grpCapsuleCloud

Description
    One capsule of the cloud: its membrane, the velocity u = u_l + u_g of
    its points in the current state, and the state of its time integration.

    Volume conservation (docs/coupling.md): the discrete velocity does not
    conserve the enclosed volume exactly (the interpolated global part is
    not solenoidal).  With the flux Q = int u.n dA over the membrane,
    \verbatim
        none      the velocity as computed
        flux      u - (Q/A) n: the mean normal part, which carries all of Q
        volume    flux, and after each step the points moved along the
                  normal by (V0 - V)/A (Zhao et al. 2010)
    \endverbatim

    An imposed total force F(t) (keyword force, a Function1: buoyancy, an
    optical trap, a push in a test) acts as the point forces F w_i/A.

    The state written at write times is what a restart needs to continue
    the same trajectory: the coefficients, the previous step's velocity
    (AB2), the target volume, the accumulated volume correction and the sum
    of the periodic wraps.

SourceFiles
    capsule.C

\*---------------------------------------------------------------------------*/

#ifndef capsule_H
#define capsule_H

#include "capsuleMembrane.H"
#include "membraneTimeScheme.H"
#include "periodicLattice.H"
#include "Enum.H"
#include "Function1.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class capsule Declaration
\*---------------------------------------------------------------------------*/

class capsule
{
public:

    //- Volume conservation of the membrane
    enum class volumeCorrectionType
    {
        none,
        flux,
        volume
    };

    //- Names of the volume corrections (keyword volumeCorrection)
    static const Enum<volumeCorrectionType> volumeCorrectionNames;


private:

    // Private Data

        word name_;

        autoPtr<capsuleMembrane> membrane_;

        //- u_l + u_g at the points of the current state (corrected)
        vectorField velocity_;

        //- The velocity of the last step (AB2)
        vectorField velocity0_;
        bool hasVelocity0_;

        //- Volume kept by the correction, the sum of the corrections / V0,
        //  and the flux Q/V0 of the current velocity before its correction
        scalar targetVolume_;
        scalar volumeCorrected_;
        scalar volumeFlux_;

        //- Sum of the periodic wraps (the centre's unwrapped position is
        //  the centroid minus it)
        vector periodShift_;

        //- An imposed total force on the capsule against time (nullptr:
        //  none), spread over the membrane by area
        autoPtr<Function1<vector>> externalForce_;

        //- Viscosity of the inside / viscosity outside (1: the same)
        scalar viscosityRatio_;

        //- The state before the last step (the graceful stop)
        std::vector<double> lastGood_;
        vectorField lastGoodVelocity0_;
        bool lastGoodHasVelocity0_;


public:

    // Constructors

        //- Construct from its name and membrane (at its initial shape)
        capsule(const word& name, autoPtr<capsuleMembrane>&& membrane);

        //- No copy construct
        capsule(const capsule&) = delete;


    // Member Functions

        // Access

            const word& name() const
            {
                return name_;
            }

            const capsuleMembrane& membrane() const
            {
                return *membrane_;
            }

            capsuleMembrane& membrane()
            {
                return *membrane_;
            }

            //- u = u_l + u_g at the points of the current state
            const vectorField& velocity() const
            {
                return velocity_;
            }

            //- The velocity of the step before (AB2; restored at a
            //  restart)
            const vectorField& velocity0() const
            {
                return velocity0_;
            }

            bool hasVelocity0() const
            {
                return hasVelocity0_;
            }

            scalar targetVolume() const
            {
                return targetVolume_;
            }

            scalar volumeCorrected() const
            {
                return volumeCorrected_;
            }

            scalar volumeFlux() const
            {
                return volumeFlux_;
            }

            //- The centroid unwrapped across periodic boundaries
            point unwrappedCentre() const;

            //- The imposed total force at time t (zero if none)
            vector externalForce(const scalar t) const;

            //- Impose a total force against time
            void setExternalForce(autoPtr<Function1<vector>>&& force)
            {
                externalForce_ = std::move(force);
            }

            //- Viscosity inside / outside, lambda
            scalar viscosityRatio() const
            {
                return viscosityRatio_;
            }

            void setViscosityRatio(const scalar lambda)
            {
                viscosityRatio_ = lambda;
            }


        // The algorithm

            //- Set the velocity of the current state (steps 1 and 2) with
            //  the volume correction of the velocity
            void setVelocity
            (
                vectorField&& u,
                const volumeCorrectionType correction
            );

            //- Step 3: move the points by the time step with the velocity
            //  (the scheme's history kept here), restore the volume if
            //  asked, and wrap the capsule into the periodic domain (not in
            //  free space: lattice nullptr)
            void move
            (
                const membraneTimeScheme& scheme,
                const scalar dt,
                const scalar dt0,
                const volumeCorrectionType correction,
                const periodicLattice* lattice
            );

            //- Return to the state before the last move
            void restoreLastGood();


        // IO

            //- Read the state written by writeState
            void readState(const dictionary& dict);

            //- Write the state as a dictionary named after the capsule
            void writeState(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
