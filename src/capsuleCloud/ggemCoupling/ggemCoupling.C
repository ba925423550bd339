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

#include "ggemCoupling.H"
#include "screenedForcing.H"
#include "calculatedFvPatchFields.H"
#include "localPairSum.H"
#include "levelledOwners.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ggemCoupling::ggemCoupling
(
    const volVectorField& U,
    const scalar eta,
    const capsuleCloudSettings& settings,
    stepTimings& timings
)
:
    U_(U),
    mesh_(U.mesh()),
    kernel_(eta, settings.alpha(), settings.xi(), settings.cutoffAlpha()),
    localOperator_(localOperator::New(settings.ggemDict(), kernel_)),
    lattice_(U.mesh()),
    freeSpace_(settings.freeSpace()),
    backgroundGradient_(settings.backgroundGradient()),
    fixedPoints_(settings.fixedPoints()),
    fixedForces_(settings.fixedForces()),
    sources_(),
    sourceOrigin_(),
    sourceForces_(),
    sourceBins_(),
    sourceBounds_(),
    refinedSourceBins_(),
    nPointSources_(0),
    nPoints_(0),
    rankBoxes_(),
    pairTargets_(),
    sourcesHeld_(),
    sourcesUndivided_(0),
    shifts_(1, Zero),
    nearSurfaceCorrection_
    (
        settings.nearSurfaceCorrection()
     && localOperator_->correctsNearSurfaces()
    ),
    distributed_(Pstream::parRun() && settings.distributeCapsules()),
    capsules_(nullptr),
    capsuleCentres_(),
    capsuleRadii_(),
    smoothedDensities_(),
    projections_(),
    // Bins of half the cut-off: a query visits 3.7 times the points within
    // the cut-off instead of 6.4 (pointBins)
    cellBins_
    (
        new pointBins(U.mesh().C().primitiveField(), 0.5*kernel_.cutoff())
    ),
    rhoGlobal_
    (
        IOobject
        (
            "rhoGlobal",
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        U.mesh(),
        dimensionedVector(dimAcceleration, Zero)
    ),
    wallCorrection_(U.mesh().boundary().size()),
    faceBins_(U.mesh().boundary().size()),
    wallCorrectionValid_(false),
    forcingName_(),
    timings_(timings),
    contrast_(nullptr)
{
    movedCapsules_ = 0;
    if (distributed_)
    {
        rankBoxes_.setSize(Pstream::nProcs());
        rankBoxes_[Pstream::myProcNo()] = boundBox(mesh_.points(), false);
        Pstream::gatherList(rankBoxes_);
        Pstream::scatterList(rankBoxes_);

        Info<< "Capsules: the local sum's pairs by place (each point's on"
            << " the rank whose box holds it, each rank's sources its points"
            << " and their ghosts within the cut-off); each capsule's own"
            << " work on one of " << Pstream::nProcs() << " ranks (capsule i"
            << " on rank i mod " << Pstream::nProcs() << " at first, then"
            << " on the rank of its centre, levelled by the work of the last"
            << " local sum), its forces shared, the membrane velocities"
            << " summed" << nl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ggemCoupling::update(const PtrList<capsule>& capsules)
{
    clockValue clock(true);

    // Membrane points and point forces
    DynamicList<point> pts;
    DynamicList<vector> fs;
    for (const capsule& c : capsules)
    {
        pts.append(c.membrane().points());
        fs.append(c.membrane().pointForces());
    }
    pts.append(fixedPoints_);
    fs.append(fixedForces_);

    // Each capsule's bounding sphere; its smoothed density and surface for
    // the near-surface correction built when first needed
    capsules_ = &capsules;
    capsuleCentres_.setSize(capsules.size());
    capsuleRadii_.setSize(capsules.size());
    forAll(capsules, ci)
    {
        const pointField x(capsules[ci].membrane().points());
        const point c = average(x);
        scalar R = 0;
        forAll(x, p)
        {
            R = max(R, mag(x[p] - c));
        }
        capsuleCentres_[ci] = c;
        capsuleRadii_[ci] = R;
    }
    smoothedDensities_.clear();
    smoothedDensities_.setSize(capsules.size());
    projections_.clear();
    projections_.setSize(capsules.size());

    nPoints_ = pts.size() - fixedPoints_.size();
    nPointSources_ = nPoints_;
    sourcesHeld_.clear();
    sourcesUndivided_ = pts.size();
    if (freeSpace_)
    {
        sourceOrigin_ = identity(pts.size());
        sources_.transfer(pts);
        sourceForces_.transfer(fs);
        timings_.spreading += stepTimings::lap(clock);
        return;
    }

    // No sources (every capsule has left): no forcing, no corrections
    if (pts.empty())
    {
        sources_.clear();
        sourceOrigin_.clear();
        sourceForces_.clear();
        sourceBins_.clear();
        sourceBounds_ = boundBox();
        refinedSourceBins_.clear();
        pairTargets_.clear();
        shifts_ = List<vector>(1, Zero);
        rhoGlobal_.primitiveFieldRef() = Zero;
        rhoGlobal_.correctBoundaryConditions();
        timings_.spreading += stepTimings::lap(clock);
        wallCorrectionValid_ = false;
        return;
    }

    // The points whose pairs this rank sums (distributed: by place)
    if (distributed_)
    {
        pairTargets_.setSize(nPoints_);
        forAll(pairTargets_, i)
        {
            pairTargets_[i] = (pointRank(pts[i]) == Pstream::myProcNo());
        }
    }
    else
    {
        pairTargets_.clear();
    }

    // The points and their periodic images within the cut-off of a target:
    // this rank's cells and faces, and its targets of the local sum (every
    // membrane point, or with distributed work the points in its box and
    // those it takes outside).  A source beyond adds nothing to any of its
    // sums; all of them, every point once per period shift, were most of a
    // suspension's heap on every rank.  The bins are those of all the
    // images (the box of their union), so that each sum runs in the order
    // it would over all
    const boundBox bb(pts, false);
    shifts_ = lattice_.shifts(bb, kernel_.cutoff());
    const List<vector>& shifts = shifts_;
    const List<boundBox> reach(sourceReach(pts));
    // (the count a rank that sums every pair would hold, for the log)
    const boundBox undivided(everyTargetReach(pts));
    auto reached = [&reach](const point& y)
    {
        for (const boundBox& b : reach)
        {
            if (b.contains(y))
            {
                return true;
            }
        }
        return false;
    };
    // The real points first (the membrane points, then the fixed forces):
    // the local sum's targets are the first ones
    boundBox grid(bb);
    DynamicList<point> xs(pts.size());
    DynamicList<label> origin(pts.size());
    DynamicList<vector> fxs(pts.size());
    nPointSources_ = 0;
    sourcesUndivided_ = pts.size();
    forAll(pts, i)
    {
        if (reached(pts[i]))
        {
            xs.append(pts[i]);
            origin.append(i);
            fxs.append(fs[i]);
            nPointSources_ += (i < nPoints_);
        }
    }
    for (const vector& s : shifts)
    {
        if (magSqr(s) == 0)
        {
            continue;
        }
        grid.add(bb.min() + s);
        grid.add(bb.max() + s);
        forAll(pts, i)
        {
            const point y(pts[i] + s);
            if (distributed_)
            {
                sourcesUndivided_ += undivided.contains(y);
            }
            if (reached(y))
            {
                xs.append(y);
                origin.append(i);
                fxs.append(fs[i]);
            }
        }
    }
    if (!distributed_)
    {
        sourcesUndivided_ = xs.size();
    }
    else
    {
        sourcesHeld_.setSize(Pstream::nProcs(), Zero);
        sourcesHeld_[Pstream::myProcNo()] = xs.size();
        Pstream::listCombineGather(sourcesHeld_, plusEqOp<label>());
        Pstream::listCombineScatter(sourcesHeld_);
    }
    sources_.transfer(xs);
    sourceOrigin_.transfer(origin);
    sourceForces_.transfer(fxs);
    sourceBins_.reset(new pointBins(sources_, 0.5*kernel_.cutoff(), grid));
    sourceBounds_ = boundBox(sources_, false);

    // rho_g = sum_i f_i g(x - x_i) at the cell centres (each cell a sum
    // over the sources in the bins around it: screenedForcing), in the
    // bins cut in eight: rows closer to the sphere, fewer candidates beyond
    // the cut-off for its vector loop (the suspension box L = 16: 200
    // against 234 ms per step; cut in 27, 223-314 ms)
    vectorField& rho = rhoGlobal_.primitiveFieldRef();
    refinedSourceBins_.reset
    (
        new pointBins(*sourceBins_, boolList(sources_.size(), true), 2)
    );
    const screenedForcing forcing
    (
        kernel_, *refinedSourceBins_, sourceForces_
    );
    const volVectorField& C = rhoGlobal_.mesh().C();
    forAll(rho, celli)
    {
        rho[celli] = forcing(C[celli]);
    }
    rhoGlobal_.correctBoundaryConditions();

    timings_.spreading += stepTimings::lap(clock);

    wallCorrectionValid_ = false;
}


bool Foam::ggemCoupling::owns(const label ci) const
{
    return !distributed_ || ownerOf(ci) == Pstream::myProcNo();
}


Foam::label Foam::ggemCoupling::ownerOf(const label ci) const
{
    return ci < owners_.size() ? owners_[ci] : ci % Pstream::nProcs();
}


Foam::label Foam::ggemCoupling::pointRank(const point& x) const
{
    forAll(rankBoxes_, r)
    {
        if (rankBoxes_[r].contains(x))
        {
            return r;
        }
    }

    // Outside every box (a membrane across a periodic side, not yet moved
    // back): the nearest, whose reach then takes the point in
    label nearest = 0;
    scalar d2 = GREAT;
    forAll(rankBoxes_, r)
    {
        const boundBox& b = rankBoxes_[r];
        const vector d(max(max(b.min() - x, x - b.max()), vector::zero));
        if (magSqr(d) < d2)
        {
            d2 = magSqr(d);
            nearest = r;
        }
    }
    return nearest;
}


Foam::boundBox Foam::ggemCoupling::everyTargetReach
(
    const UList<point>& pts
) const
{
    const vector rc(vector::uniform(kernel_.cutoff()));
    boundBox b(pts, false);
    b.add(boundBox(mesh_.points(), false));
    return boundBox(b.min() - rc, b.max() + rc);
}


Foam::List<Foam::boundBox> Foam::ggemCoupling::sourceReach
(
    const UList<point>& pts
) const
{
    if (!distributed_)
    {
        return List<boundBox>(1, everyTargetReach(pts));
    }

    const vector rc(vector::uniform(kernel_.cutoff()));
    DynamicList<boundBox> reach(2);

    const boundBox& own = rankBoxes_[Pstream::myProcNo()];
    reach.append(boundBox(own.min() - rc, own.max() + rc));
    boundBox outside;
    forAll(pairTargets_, i)
    {
        if (pairTargets_[i] && !own.contains(pts[i]))
        {
            outside.add(pts[i]);
        }
    }
    if (!outside.empty())
    {
        reach.append(boundBox(outside.min() - rc, outside.max() + rc));
    }
    return List<boundBox>(std::move(reach));
}


void Foam::ggemCoupling::capsulesChanged(const labelUList& previous)
{
    // The capsules that stay keep their ranks (a reset to i mod P moved
    // most of a device's capsules, and gave the next local sum scattered,
    // unlevelled owners, at every release and removal)
    labelList owners(previous.size());
    forAll(owners, ci)
    {
        owners[ci] =
            previous[ci] >= 0 ? ownerOf(previous[ci]) : ci % Pstream::nProcs();
    }
    owners_.transfer(owners);
}


void Foam::ggemCoupling::balanceOwners
(
    const scalarUList& work,
    const scalarUList& rankPairs
) const
{
    sumOwners_.setSize(work.size());
    rankWork_ = rankPairs;
    forAll(work, ci)
    {
        sumOwners_[ci] = ownerOf(ci);
        rankWork_[sumOwners_[ci]] += work[ci];
    }
    // Each capsule on the rank whose box holds its centre, the loads then
    // levelled by the capsules nearest the lighter ranks
    labelList preferred(work.size());
    forAll(preferred, ci)
    {
        preferred[ci] = pointRank(capsuleCentres_[ci]);
    }
    owners_ = levelledOwners
    (
        preferred, work, capsuleCentres_, rankBoxes_, rankPairs
    );
    forAll(owners_, ci)
    {
        movedCapsules_ += (owners_[ci] != sumOwners_[ci]);
    }
}


const Foam::vectorField& Foam::ggemCoupling::smoothedDensity
(
    const label ci
) const
{
    if (!smoothedDensities_.set(ci))
    {
        smoothedDensities_.set
        (
            ci,
            tangentialDensity((*capsules_)[ci].membrane()).ptr()
        );
    }
    return smoothedDensities_[ci];
}


const Foam::surfaceProjection& Foam::ggemCoupling::projection
(
    const label ci
) const
{
    if (!projections_.set(ci))
    {
        const capsuleMembrane& m = (*capsules_)[ci].membrane();
        projections_.set
        (
            ci,
            new surfaceProjection
            (
                m.coarseTransform(),
                m.coefficients(),
                m.coarseElements().n,
                smoothedDensity(ci)
            )
        );
    }
    return projections_[ci];
}


Foam::tmp<Foam::vectorField> Foam::ggemCoupling::localVelocityAtSources
(
    const UList<point>& x,
    const boolUList& mine,
    labelUList* evaluated
) const
{
    if (!sourceBins_.valid())
    {
        return tmp<vectorField>(new vectorField(x.size(), Zero));
    }
    if (x.size() != nPoints_)
    {
        FatalErrorInFunction
            << x.size() << " membrane points against the " << nPoints_
            << " of the last update" << abort(FatalError);
    }
    return localPairSum
    (
        kernel_, *sourceBins_, sourceForces_, sourceOrigin_,
        SubList<point>(sources_, nPointSources_), nPoints_, mine, evaluated
    );
}


Foam::tmp<Foam::volVectorField> Foam::ggemCoupling::totalVelocity() const
{
    tmp<volVectorField> tUtotal
    (
        new volVectorField
        (
            IOobject
            (
                "Utotal",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            U_,
            calculatedFvPatchVectorField::typeName
        )
    );
    volVectorField& Utotal = tUtotal.ref();

    vectorField& ut = Utotal.primitiveFieldRef();
    const screenedStokeslet& G = kernel_;
    forAll(sources_, i)
    {
        const vector& f = sourceForces_[i];
        cellBins_->forNeighbours
        (
            sources_[i],
            G.cutoff(),
            [&](const label celli, const vector& r, const scalar)
            {
                ut[celli] += G.localVelocity(r, f);
            }
        );
    }

    // On the walls and inlets: u_g + u_l = u_wall
    volVectorField::Boundary& utb = Utotal.boundaryFieldRef();
    forAll(utb, patchi)
    {
        if (!utb[patchi].coupled())
        {
            utb[patchi] =
                U_.boundaryField()[patchi]
              + wallCorrection(mesh_.boundary()[patchi]);
        }
    }

    return tUtotal;
}


// ************************************************************************* //
