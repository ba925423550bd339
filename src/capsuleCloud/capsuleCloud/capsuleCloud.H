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
    Foam::capsuleCloud

Group
    grpCapsuleCloud

Description
    The capsules of a case and the algorithm of one time step (paper
    section 2.2), which the solver calls in the paper's order:

      computeLocalVelocity()   1. u_l at the membrane points
      (the global Stokes solve, by the solver)
      addGlobalVelocity()      2. + u_g interpolated at the points
      move()                   3. the points by the time step
      computeForces()          4. force density of each membrane
      updateGlobalForcing()    5. rho_g and the wall corrections

    Its parts: capsuleCloudSettings (the dictionary), capsule (membrane and
    integration state), membraneTimeScheme (run-time selected), ggemCoupling
    (sources, spreading, the local operator, wall corrections,
    interpolation).  docs/architecture.md shows how data flows through a
    step.

    The cloud is registered on the mesh as "capsules"; the capsuleForce
    fvOption, the ggemVelocity boundary condition and the function objects
    (capsuleTimeSeries, capsuleVTK) find it there.  All processors hold all
    capsules.

    State (membrane coefficients, previous velocity) is written to
    <time>/uniform/capsules through a temporary file and a rename; a run
    starting from a time with that file continues the same trajectory.

Usage
    constant/capsuleProperties:
    \verbatim
    active              yes;    // no: the case has no capsules
    ggem
    {
        alpha           2;      // screening parameter [1/length]
        xi              6;      // regularisation, xi > alpha (width 1/xi)
        cutoff          4;      // cut-off radius in units of 1/alpha
        localOperator   extrapolatedRegularisedSum;  // (docs/coupling.md)
    }
    timeScheme          AB2;    // Euler | AB2 (second order)
    velocityScale       1;      // U of Ca = eta U/Es (gammaDot a, Ubar)
    shearPlane                  // plane of the Taylor parameter D
    {
        flowDirection       (1 0 0);
        gradientDirection   (0 1 0);
    }
    writeTotalVelocity  yes;    // write Utotal = U + u_l at write times
    SI                          // optional: also write the series in SI
    {
        viscosity   1e-3;       // eta of the fluid [Pa s]
        length      5e-6;       // one length unit of the case [m]
        Es          2.1e-6;     // Es of the first capsule [N/m]
    }
    freeSpace                   // optional: unbounded flow, no mesh solve
    {
        backgroundGradient  (0 1 0 0 0 0 0 0 0);  // u = L.x: shear u_x = y
    }
    volumeCorrection    flux;   // none | flux | volume (docs/coupling.md)
    maxDilation         5;      // unstable beyond this local area ratio
    contact                     // optional (contactModel; default none)
    {
        type        softRepulsion;
        range       0.1;
        pressure    0.5;
    }
    pointForces                 // optional fixed regularised point forces
    {
        f0 { position (0 1.5 0); force (1 0 0); }
    }
    capsules
    {
        capsule0
        {
            centre          (0 0 0);
            N               16;
            M               32;
            law             neoHookean;
            Ca              0.3;    // or Es (one of them)
            CB              0;      // or bendingModulus (default 0)
            force           (0 0 0);    // optional imposed total force
                                        // (a Function1 of time)
            referenceShape  { type sphere; radius 1; }
        }
    }
    \endverbatim

SourceFiles
    capsuleCloud.C
    capsuleCloudForces.C
    capsuleCloudIO.C
    capsuleCloudChecks.C
    capsuleCloudInOut.C
    capsuleCloudWallGaps.C

\*---------------------------------------------------------------------------*/

#ifndef capsuleCloud_H
#define capsuleCloud_H

#include "regIOobject.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "PtrList.H"

#include "capsule.H"
#include "capsuleCloudSettings.H"
#include "membraneTimeScheme.H"
#include "ggemCoupling.H"
#include "viscosityContrast.H"
#include "contactModel.H"
#include "capsuleRelease.H"
#include "stepTimings.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class capsuleCloud Declaration
\*---------------------------------------------------------------------------*/

class capsuleCloud
:
    public regIOobject
{
    // Private Data

        //- The velocity field (the global part) and its mesh
        const volVectorField& U_;
        const fvMesh& mesh_;

        //- constant/capsuleProperties
        autoPtr<IOdictionary> dict_;

        //- Viscosity (eta; unit density)
        scalar eta_;

        //- The settings of the dictionary
        capsuleCloudSettings settings_;

        //- Time spent per part (output included), and at the last report
        mutable stepTimings timings_;
        stepTimings reported_;

        //- Wall-clock time since the last report: the whole step, the
        //  parts not timed above (the function objects, the output)
        //  included
        clockValue stepClock_;

        //- The capsules' changes of rank at the last report (parallel)
        label reportedMoves_;

        //- The capsules
        PtrList<capsule> capsules_;

        //- Time integration of the membrane points
        autoPtr<membraneTimeScheme> timeScheme_;

        //- The coupling to the flow
        ggemCoupling coupling_;

        //- Contact forces between membranes and with the walls
        autoPtr<contactModel> contact_;

        //- The boundary-integral equation of capsules with viscosityRatio
        //  != 1 (idle while every capsule has 1), and the failure of its
        //  last solve (empty: none)
        viscosityContrast contrast_;
        string contrastProblem_;

        //- The wall faces (this processor's) for the contact forces
        contactModel::wallFaces walls_;

        //- Each capsule's smallest gap to another membrane and to a wall
        //  at the last force evaluation (GREAT beyond twice the range)
        scalarList gapCapsule_, gapWall_;

        //- u_l at each capsule's points (step 1), until u_g joins it
        PtrList<vectorField> localVelocity_;

        //- Time step index of the last move
        label stepIndex_;

        //- The state was read at the start time (a restart)
        bool restarted_;

        //- The patches through which capsules leave (outlets)
        labelList outletPatches_;

        //- The capsules that have left, in order
        DynamicList<word> removed_;

        //- Capsules entering at an inlet (none without 'release')
        autoPtr<capsuleRelease> release_;

        //- Each capsule's gap to the walls (-1 beyond its radius), the
        //  wall faces of this rank and the cell list of their centres
        scalarList wallGap_;
        labelList wallFaceLabels_;
        scalar wallFaceSize_;
        autoPtr<pointBins> wallFaceBins_;


    // Private Member Functions

        //- Read the state written at the start time, if any
        bool readState();

        //- Fatal errors for a set-up that cannot run (before any output)
        void checkSetup() const;

        //- The first problem of the current state (instability())
        string findInstability() const;

        //- The faces of the wall patches (contact with the walls)
        void collectWallFaces();

        //- Each capsule's membrane forces (computeForces on its owner) to
        //  every rank
        void shareMembraneForces();

        //- Add the imposed and the contact forces to the membranes this
        //  rank owns (all, unless the work is distributed), from their
        //  points and those of the membranes within the contact's reach
        void addExternalForces();

        //- The shifts of the membranes' periodic images that can touch
        //  another membrane (zero first); zero alone in free space, where
        //  the mesh's periods are not the flow's
        List<vector> imageShifts() const;

        //- Add the contact forces between the membranes (points x, weights
        //  w) to F, with the periodic images, on the targets; their gaps
        //  (GREAT for the others)
        void addMembraneContact
        (
            const UList<pointField>& x,
            const UList<scalarField>& w,
            const boolUList& targets,
            List<vectorField>& F,
            scalarList& gaps
        ) const;

        //- Each capsule's gap to the walls (step 4)
        void computeWallGaps();

        //- The per-capsule lists after capsules left or entered
        //  (previous: each capsule's index before, -1 for a new one)
        void capsulesChanged(const labelUList& previous);

        //- Keep only the capsules with keep, in their order
        void keepCapsules(const boolUList& keep);

        //- Capsules appended after the first 'before'
        void capsulesAppended(const label before);


public:

    //- Runtime type information
    TypeName("capsuleCloud");


    // Constructors

        //- Construct from the velocity, the viscosity and the dictionary;
        //  reads the state at the start time
        capsuleCloud
        (
            const volVectorField& U,
            const dimensionedScalar& nu,
            autoPtr<IOdictionary>&& dict
        );

        //- No copy construct
        capsuleCloud(const capsuleCloud&) = delete;


    // Selectors

        //- The cloud of a case with an active constant/capsuleProperties,
        //  else nullptr
        static autoPtr<capsuleCloud> New
        (
            const volVectorField& U,
            const dimensionedScalar& nu
        );


    //- Destructor
    virtual ~capsuleCloud() = default;


    // Static Member Functions

        //- The cloud registered on a mesh, or nullptr
        static const capsuleCloud* find(const objectRegistry& obr);


    // Member Functions

        // Access

            const fvMesh& mesh() const
            {
                return mesh_;
            }

            //- The settings of constant/capsuleProperties
            const capsuleCloudSettings& settings() const
            {
                return settings_;
            }

            //- The capsules
            const PtrList<capsule>& capsules() const
            {
                return capsules_;
            }

            //- The index of a capsule of the cloud in capsules() (-1: not
            //  one of them)
            label index(const capsule& c) const;

            //- The coupling to the flow
            const ggemCoupling& coupling() const
            {
                return coupling_;
            }

            //- Whether anything moves (capsules, not only fixed forces)
            bool moving() const
            {
                return !capsules_.empty();
            }

            //- Unbounded flow without the mesh (no global solve needed)
            bool freeSpace() const
            {
                return coupling_.freeSpace();
            }

            //- The state was read at the start time: the velocity field
            //  read with it is the global solution of that state
            bool restarted() const
            {
                return restarted_;
            }

            //- Viscosity eta
            scalar viscosity() const
            {
                return eta_;
            }

            //- Time step index of the current state
            label stepIndex() const
            {
                return stepIndex_;
            }

            //- Time spent per part (summed)
            const stepTimings& timings() const
            {
                return timings_;
            }

            //- The contact model
            const contactModel& contact() const
            {
                return *contact_;
            }

            //- Each capsule's smallest distance to another membrane's points
            //  (GREAT beyond twice the contact range, or without contact)
            const scalarList& gapToCapsules() const
            {
                return gapCapsule_;
            }

            //- Each capsule's smallest distance to a wall (GREAT beyond
            //  twice the contact range, or without contact)
            const scalarList& gapToWalls() const
            {
                return gapWall_;
            }

            //- Each capsule's gap to the walls: the smallest distance of
            //  its points to a wall face of any shape (-1 beyond its
            //  radius; every step, with or without contact)
            const scalarList& wallGaps() const
            {
                return wallGap_;
            }


        // The algorithm

            //- Step 1: the local velocity u_l at the membrane points
            void computeLocalVelocity();

            //- Step 2, after the global solve: u = u_l + u_g at the
            //  membrane points, with the volume correction of the velocity
            void addGlobalVelocity();

            //- Step 3: move the membrane points by the time step
            void move();

            //- After step 3: remove the capsules that leave through an
            //  outlet (points outside the mesh, each nearer an outlet face
            //  than any other boundary face); their last membrane is
            //  written to VTK/removed/<name>_<time>.vtp.  The number removed
            label removeLeaving();

            //- The names of the capsules that have left
            const DynamicList<word>& removed() const
            {
                return removed_;
            }

            //- After step 3: add the capsules released at the inlet by
            //  this time ('release'); the number added
            label releaseEntering();

            //- Step 4: the force density of every membrane, with the
            //  imposed forces and the contact forces
            void computeForces();

            //- Step 5: the sources, rho_g, and clear the wall corrections
            void updateGlobalForcing();


        // Stability

            //- What makes the current state unstable (empty if nothing):
            //  non-finite values, a local area ratio beyond maxDilation,
            //  a folded membrane, a volume off by a factor 2, membrane
            //  points outside the mesh
            string instability() const;

            //- Return to the state before the last move, its forces and
            //  forcing (its velocity is kept: the move did not change it)
            void restoreLastGood();

            //- Smallest membrane point spacing sqrt(area/points)
            scalar minPointSpacing() const;

            //- Estimate of the largest stable time step of the membranes
            //  (docs/coupling.md)
            scalar stableTimeStep() const;


        // Checks

            //- Fatal error if the global forcing reaches no equation (no
            //  capsuleForce fvOption attached), after fvOptions are built
            void checkForcing() const;

            //- Print the time spent in each part since the last report,
            //  the move and the wall clock of the whole step; in parallel
            //  also each part on its slowest rank (a collective call)
            void reportTimings(const scalar globalSolveTime);


        // IO

            //- Write the state (membrane coefficients, AB2 velocity)
            virtual bool writeData(Ostream& os) const;

            //- Write the state atomically, and Utotal if asked
            virtual bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
