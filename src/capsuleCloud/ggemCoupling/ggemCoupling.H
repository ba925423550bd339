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
    Foam::ggemCoupling

Group
    grpCapsuleCloud

Description
    The coupling of the membranes' point forces to the flow by the General
    Geometry Ewald-like Method (paper section 2.1).  Each membrane point
    x_i carries the point force f_i it exerts on the fluid; the velocity is
    u = u_l + u_g:

    - local part, analytic: u_l(x) = sum_i G_l(x - x_i).f_i with the
      screened Stokeslet G_l of eq. 4 (screenedStokeslet), summed over the
      sources within the cut-off by a cell list (pointBins), periodic
      images included; at a membrane's own points the local operator
      (localOperator, run-time selectable) corrects the sum towards the
      single-layer integral, and at points of other surfaces within
      3.5/xi of a membrane (other membranes, wall faces) the plane layer's
      regularisation error at the closest point is added
      (surfaceProjection, screenedStokeslet::planeDefect);
    - global part, on the mesh: the Stokes flow forced by
      rho_g(x) = sum_i f_i g(x - x_i) at the cell centres (eq. 3; the
      capsuleForce fvOption adds it), with the boundary values
      u_g = u_wall - u_l on the faces of the patches whose condition is a
      ggemCorrectedBoundary (ggemVelocity), interpolated to the membrane
      points (cellPoint, with the point values of coupledPointInterpolation:
      those of volPointInterpolation were wrong in parallel where periodic
      sides meet each other or a processor boundary).  In a closed domain
      the correction is balanced to zero net flux, as the exact u_l has.

    In free space (no mesh solve) u = L.x + sum_i G_xi(x - x_i).f_i, the
    GGEM split of the regularised Stokeslet undone, without periodic
    images.

    All processors hold all membranes; a membrane point's global velocity
    comes from the lowest-numbered processor whose cells hold it.  In
    parallel the work is divided, the membrane velocities summed over the
    ranks:
    - the local sum's pairs by place: a point's pairs on the lowest rank
      whose box holds it (the nearest box for a point outside all), and a
      rank holds as sources only the points and images within the cut-off
      of its box and of its points outside it: its own and its ghosts,
      all that its pairs, its cells' forcing and its faces' corrections
      sum.  A pair is evaluated by the rank of its lower point, which holds
      the other (localPairSum);
    - each capsule's own work by one rank: its membrane, imposed and
      contact forces in step 4 (capsuleCloud, shared with the other ranks;
      the contact from the membranes within its reach, the rank's ghost
      capsules) and in step 1 its local operator and its near-surface
      terms.  Capsule i is first on rank i mod P; each local sum counts the
      ranks' pairs and each capsule's work (the closest-point searches and
      the operator in their measured cost of kernel evaluations), and the
      capsules go to the rank whose box holds their centre, those nearest
      a lighter rank moved to it until the loads meet (levelledOwners, the
      same on every rank).

SourceFiles
    ggemCoupling.C
    ggemCouplingVelocity.C
    ggemCouplingWalls.C
    ggemCouplingNearSurfaces.C

\*---------------------------------------------------------------------------*/

#ifndef ggemCoupling_H
#define ggemCoupling_H

#include "volFields.H"
#include "PtrList.H"
#include "capsule.H"
#include "capsuleCloudSettings.H"
#include "screenedStokeslet.H"
#include "localOperator.H"
#include "pointBins.H"
#include "surfaceProjection.H"
#include "periodicLattice.H"
#include "coupledPointInterpolation.H"
#include "stepTimings.H"
#include "viscosityContrast.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class ggemCoupling Declaration
\*---------------------------------------------------------------------------*/

class ggemCoupling
{
    // Private Data

        //- The velocity field (the global part) and its mesh
        const volVectorField& U_;
        const fvMesh& mesh_;

        //- GGEM kernels
        screenedStokeslet kernel_;

        //- The local velocity at each membrane's own points
        autoPtr<localOperator> localOperator_;

        //- Periodic translations of the mesh
        periodicLattice lattice_;

        //- Unbounded flow u = L.x + ... without the mesh
        bool freeSpace_;
        tensor backgroundGradient_;

        //- Fixed point forces (validation: a regularised Stokeslet)
        pointField fixedPoints_;
        vectorField fixedForces_;

        //- Sources: membrane points and fixed point forces, then their
        //  periodic images, those within the cut-off of this rank's targets
        //  (with distributed work the rank's own points and its ghosts);
        //  the point of which each is the image, the number of membrane
        //  points at the front and of membrane points in all
        pointField sources_;
        labelList sourceOrigin_;
        vectorField sourceForces_;
        autoPtr<pointBins> sourceBins_;
        boundBox sourceBounds_;

        //- The sources in sourceBins_' bins cut in eight: the spreading's
        //  and the wall correction's vector loops
        autoPtr<pointBins> refinedSourceBins_;
        label nPointSources_;
        label nPoints_;

        //- Each rank's box (its mesh points'; distributed work)
        List<boundBox> rankBoxes_;

        //- The membrane points whose pairs of the local sum this rank
        //  evaluates (distributed: the points in its box, pointRank)
        boolList pairTargets_;

        //- The sources held per rank in the last update, and the number a
        //  rank holds that does not divide the sum (distributed work)
        labelList sourcesHeld_;
        label sourcesUndivided_;

        //- Periodic shifts of the sources' images (zero among them)
        List<vector> shifts_;

        //- Whether other surfaces near a membrane are corrected
        //  (ggem/nearSurfaceCorrection, default yes, with an operator
        //  above first order)
        bool nearSurfaceCorrection_;

        //- Whether each capsule's own work (its targets of the local sum,
        //  its operator, its near-surface terms) is done by one rank, the
        //  membrane velocities then summed over the ranks (parallel runs,
        //  distributeCapsules)
        bool distributed_;

        //- The capsules of the last update, their bounding spheres
        const PtrList<capsule>* capsules_;
        List<point> capsuleCentres_;
        scalarList capsuleRadii_;

        //- Each membrane's smoothed tangential density and its surface for
        //  the near-surface correction, built when first needed per update
        mutable PtrList<vectorField> smoothedDensities_;
        mutable PtrList<surfaceProjection> projections_;

        //- Cell centres in bins (the mesh does not move)
        autoPtr<pointBins> cellBins_;

        //- Global forcing rho_g at the cell centres
        volVectorField rhoGlobal_;

        //- The cell of each point of the last located list (-1: not on
        //  this processor), where the next search of a list of the same
        //  length starts: a membrane point moves a fraction of a cell per
        //  step, and the checks, the removal and the interpolation locate
        //  the same points
        mutable labelList cellHints_;

        //- The rank that does each capsule's own work (balanceOwners after
        //  each local sum); empty: capsule i on rank i mod P
        mutable labelList owners_;

        //- The ranks that did the capsules' last local sum
        mutable labelList sumOwners_;

        //- Each rank's work in the last local sum (kernel evaluations),
        //  and the number of times a capsule changed rank (in all)
        mutable scalarList rankWork_;
        mutable label movedCapsules_;

        //- The (wrapped) points of that search
        mutable pointField cellHintPoints_;

        //- The cell-to-point interpolation of u_g (built at first use)
        mutable autoPtr<coupledPointInterpolation> pointInterpolation_;

        //- Wall corrections u_l at the face centres, per patch (lazy)
        mutable PtrList<vectorField> wallCorrection_;
        mutable PtrList<pointBins> faceBins_;
        mutable bool wallCorrectionValid_;

        //- The fvOption that adds rho_g (empty: none attached)
        mutable word forcingName_;

        //- Time spent per part
        stepTimings& timings_;

        //- The viscosity contrast, whose double layers the wall correction
        //  includes (nullptr: none attached)
        const viscosityContrast* contrast_;


    // Private Member Functions

        //- u_l at the faces of every corrected patch, flux-balanced in a
        //  closed domain (every boundary of U fixes the value)
        void computeWallCorrections() const;

        //- Add to u at the points x (binned in bins) the plane layer's
        //  correction of the membranes 'from' (and their periodic images)
        //  within planeDefectRange, except a point's own membrane (owner:
        //  its capsule, or empty for none).  With work (one per capsule)
        //  each membrane's cost in the closest-point searches is added to
        //  it, in kernel evaluations (balanceOwners)
        void correctNearSurfaces
        (
            const UList<point>& x,
            const pointBins& bins,
            const labelUList& owner,
            const labelUList& from,
            UList<vector>& u,
            scalarUList* work = nullptr
        ) const;

        //- The rank of capsule ci's own work (distributed)
        label ownerOf(const label ci) const;

        //- The rank whose pairs of the local sum a membrane point takes
        //  (distributed): the lowest whose box holds it, else the nearest
        label pointRank(const point& x) const;

        //- The box of all the points and this rank's mesh, grown by the
        //  cut-off: the sources of a rank that sums every target
        boundBox everyTargetReach(const UList<point>& pts) const;

        //- The boxes within the cut-off of which the sources are kept: the
        //  box of all points and the mesh (each rank every target), or
        //  with distributed work this rank's box and the points it takes
        //  outside it (pairTargets_), each grown by the cut-off
        List<boundBox> sourceReach(const UList<point>& pts) const;

        //- Each capsule's rank for the next steps: by its centre's place,
        //  levelled by its work in kernel evaluations onto the ranks' own
        //  pairs' (rankPairs), known to every rank (levelledOwners: the
        //  same on every rank)
        void balanceOwners
        (
            const scalarUList& work,
            const scalarUList& rankPairs
        ) const;

        //- The smoothed tangential density J^(-1/2) P S[P J^(1/2) f] of
        //  capsule ci (cached until the next update)
        const vectorField& smoothedDensity(const label ci) const;

        //- Capsule ci's surface and smoothed density (cached until the
        //  next update)
        const surfaceProjection& projection(const label ci) const;

        //- The smoothed tangential density J^(-1/2) P S[P J^(1/2) f] of a
        //  membrane's force density (the local operator's input)
        tmp<vectorField> tangentialDensity(const capsuleMembrane& m) const;


public:

    // Constructors

        //- Construct from the velocity, the viscosity and the settings
        ggemCoupling
        (
            const volVectorField& U,
            const scalar eta,
            const capsuleCloudSettings& settings,
            stepTimings& timings
        );

        //- No copy construct
        ggemCoupling(const ggemCoupling&) = delete;


    // Member Functions

        // Access

            const screenedStokeslet& kernel() const
            {
                return kernel_;
            }

            const localOperator& ownSurfaceOperator() const
            {
                return *localOperator_;
            }

            const periodicLattice& lattice() const
            {
                return lattice_;
            }

            bool freeSpace() const
            {
                return freeSpace_;
            }

            //- Whether the capsules' work is divided over the ranks
            //  (parallel, distributeCapsules)
            bool distributed() const
            {
                return distributed_;
            }

            //- Whether this rank does capsule ci's own work
            bool owns(const label ci) const;

            //- Capsules left or entered (previous: each capsule's index
            //  before, -1 for a new one): those that stay keep their ranks,
            //  a new one goes to rank i mod P until the next local sum
            void capsulesChanged(const labelUList& previous);

            //- The ranks that did the capsules' last local sum (parallel
            //  with distributed work; else empty): a restart that takes
            //  them (setOwners) sums the start state's velocities in the
            //  same order, and continues bitwise
            const labelList& lastSumOwners() const
            {
                return sumOwners_;
            }

            //- The capsules' ranks until the next local sum
            void setOwners(const labelUList& owners)
            {
                owners_ = owners;
            }

            //- Each rank's work in the last local sum, in kernel
            //  evaluations (parallel with distributed work; else empty)
            const scalarList& rankWork() const
            {
                return rankWork_;
            }

            //- The number of times a capsule changed rank, since the start
            label movedCapsules() const
            {
                return movedCapsules_;
            }

            //- The sources (points and images) each rank held in the last
            //  update (distributed work; else empty)
            const labelList& sourcesHeld() const
            {
                return sourcesHeld_;
            }

            //- The sources a rank holds that evaluates every target (the
            //  same update without distributed work)
            label sourcesUndivided() const
            {
                return sourcesUndivided_;
            }

            //- The global forcing rho_g at the cell centres
            const volVectorField& globalForcing() const
            {
                return rhoGlobal_;
            }


        // The algorithm

            //- Step 5: the sources of the membranes' point forces, rho_g,
            //  and clear the wall corrections
            void update(const PtrList<capsule>& capsules);

            //- The wall correction u_l at the face centres of a patch
            //  (zero beyond the cut-off), cached until the next update
            const vectorField& wallCorrection(const fvPatch& p) const;

            //- Step 1: u_l at the points of every membrane (the local
            //  operator's at its own points; in free space the whole
            //  velocity)
            PtrList<vectorField> localMembraneVelocities
            (
                const PtrList<capsule>& capsules
            ) const;

            //- Step 2 (after the global solve): u_g interpolated at the
            //  points of every membrane (zero in free space)
            PtrList<vectorField> globalMembraneVelocities
            (
                const PtrList<capsule>& capsules
            ) const;


        // Velocities at arbitrary points

            //- u_l at the membrane points x (all of the last update's), by
            //  symmetric pairs (localPairSum): half the kernel evaluations
            //  of the one-sided sum, equal to it to round-off; with a mask
            //  (by point) only the pairs from its points, which the sources
            //  reach
            tmp<vectorField> localVelocityAtSources
            (
                const UList<point>& x,
                const boolUList& mine = boolList(),
                labelUList* evaluated = nullptr
            ) const;

            //- u_g interpolated at the points (parallel: each from the
            //  processor holding it); points outside the mesh give a
            //  fatal error naming them
            tmp<vectorField> globalVelocity(const UList<point>& x) const;

            //- U + u_l at the cell centres, u_wall on the walls and inlets
            tmp<volVectorField> totalVelocity() const;


        // Geometry

            //- The points moved by whole periods into the periodic domain
            tmp<pointField> wrapped(const UList<point>& x) const;

            //- All membrane points in one list (one search, one parallel
            //  exchange), with each capsule's offset in it
            static pointField allPoints
            (
                const PtrList<capsule>& capsules,
                labelList& offset
            );

            //- The cells of this processor holding the points, already
            //  wrapped (-1: none): the hinted cell of the last list of the
            //  same length and its neighbours first, then the mesh's tree
            //  (the same test, polyMesh::pointInCell, so the same cell but
            //  where a point lies exactly on a face between two)
            labelList locate(const UList<point>& xw) const;

            //- Indices of the points that no processor's cells hold
            labelList pointsOutside(const UList<point>& x) const;


        // The forcing

            //- Record the fvOption that adds rho_g to the momentum equation
            void attachForcing(const word& name) const
            {
                forcingName_ = name;
            }

            //- The capsules' viscosity contrast (their double layers join
            //  the wall correction)
            void attachViscosityContrast(const viscosityContrast& vc)
            {
                contrast_ = &vc;
            }

            //- The fvOption that adds rho_g (empty: none)
            const word& forcingName() const
            {
                return forcingName_;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
