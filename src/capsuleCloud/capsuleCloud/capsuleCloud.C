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

#include "capsuleCloud.H"
#include "Time.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(capsuleCloud, 0);
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

const Foam::capsuleCloud* Foam::capsuleCloud::find(const objectRegistry& obr)
{
    return obr.findObject<capsuleCloud>("capsules");
}


Foam::autoPtr<Foam::capsuleCloud> Foam::capsuleCloud::New
(
    const volVectorField& U,
    const dimensionedScalar& nu
)
{
    // A global dictionary: in parallel it is read from the case's constant/
    IOobject io
    (
        "capsuleProperties",
        U.time().constant(),
        U.mesh(),
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return nullptr;
    }

    autoPtr<IOdictionary> dict(new IOdictionary(io));
    if (!dict->getOrDefault<bool>("active", true))
    {
        return nullptr;
    }
    return autoPtr<capsuleCloud>(new capsuleCloud(U, nu, std::move(dict)));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::capsuleCloud::capsuleCloud
(
    const volVectorField& U,
    const dimensionedScalar& nu,
    autoPtr<IOdictionary>&& dict
)
:
    regIOobject
    (
        IOobject
        (
            "capsules",
            U.time().timeName(),
            "uniform",
            U.mesh(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
    U_(U),
    mesh_(U.mesh()),
    dict_(std::move(dict)),
    eta_(nu.value()),
    settings_(*dict_, eta_),
    timings_(),
    reported_(),
    stepClock_(true),
    reportedMoves_(0),
    capsules_(settings_.newCapsules()),
    timeScheme_(membraneTimeScheme::New(*dict_)),
    coupling_(U, eta_, settings_, timings_),
    contact_(contactModel::New(*dict_)),
    contrast_
    (
        dict_->subOrEmptyDict("viscosityContrast"),
        settings_.freeSpace() ? List<vector>() : coupling_.lattice().periods(),
        settings_.distributeCapsules()
    ),
    contrastProblem_(),
    walls_(),
    gapCapsule_(capsules_.size(), GREAT),
    gapWall_(capsules_.size(), GREAT),
    localVelocity_(),
    stepIndex_(0),
    restarted_(false),
    outletPatches_(),
    removed_(),
    release_
    (
        dict_->found("release")
      ? new capsuleRelease(*dict_, settings_, U.mesh())
      : nullptr
    ),
    wallGap_(),
    wallFaceLabels_(),
    wallFaceSize_(0),
    wallFaceBins_()
{
    coupling_.attachViscosityContrast(contrast_);
    collectWallFaces();

    // The outlets: patches of the mesh, by name
    outletPatches_.setSize(settings_.outlets().size());
    forAll(outletPatches_, i)
    {
        outletPatches_[i] = capsuleCloudSettings::openPatch
        (
            mesh_.boundary(), settings_.outlets()[i], *dict_, "outlets"
        );
    }

    restarted_ = readState();
    if (restarted_)
    {
        Info<< "Capsules: continuing from the state at time "
            << mesh_.time().timeName() << endl;
    }

    // Refuse a set-up that cannot run, before anything is written
    checkSetup();

    const screenedStokeslet& G = coupling_.kernel();
    const localOperator& L = coupling_.ownSurfaceOperator();
    if (freeSpace())
    {
        Info<< "Capsules: unbounded flow u = L.x + sum G_xi.f without the "
            << "mesh, L = " << settings_.backgroundGradient() << nl;
    }
    Info<< "Capsules: " << capsules_.size() << ", fixed point forces "
        << settings_.fixedPoints().size() << ", GGEM alpha "
        << G.alpha() << ", xi " << G.xi() << ", cut-off "
        << G.cutoff() << ", local operator "
        << L.type() << " (order " << L.order()
        << " in 1/xi), time scheme " << timeScheme_->type() << ", contact "
        << contact_->type();
    if (contact_->active())
    {
        Info<< " (range " << contact_->range() << ", " << walls_.areas.size()
            << " wall faces here)";
    }
    Info<< ", periods ";
    if (freeSpace())
    {
        Info<< "none (free space)" << nl;
    }
    else
    {
        Info<< coupling_.lattice().periods() << nl;
    }
    for (const capsule& c : capsules_)
    {
        const capsuleMembrane& m = c.membrane();
        Info<< "    " << c.name() << ": N " << m.N() << ", M " << m.M()
            << ", " << m.law().type() << " Es " << m.law().Es()
            << ", bending modulus " << m.bendingModulus()
            << ", viscosity ratio " << c.viscosityRatio()
            << ", " << m.nPoints() << " points" << nl;
    }
    if (viscosityContrast::needed(capsules_))
    {
        Info<< "    viscosity contrast: GMRES to the relative residual "
            << contrast_.tolerance() << " (at most "
            << contrast_.maxIterations() << " iterations), periodic images "
            << "within " << contrast_.imageRange() << " period(s), layers "
            << "beyond ";
        if (contrast_.multipoleRange() > 0)
        {
            Info<< contrast_.multipoleRange() << " radii by their moments"
                << nl;
        }
        else
        {
            Info<< "three radii by a coarse quadrature" << nl;
        }
    }
    if (moving())
    {
        Info<< "    membrane point spacing " << minPointSpacing()
            << ", stable time step estimate " << stableTimeStep()
            << " (deltaT " << mesh_.time().deltaTValue() << ")";
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::capsuleCloud::computeLocalVelocity()
{
    localVelocity_ = coupling_.localMembraneVelocities(capsules_);
}


void Foam::capsuleCloud::addGlobalVelocity()
{
    if (localVelocity_.size() != capsules_.size())
    {
        FatalErrorInFunction
            << "the local velocity (step 1) was not computed"
            << abort(FatalError);
    }

    const PtrList<vectorField> ug
    (
        coupling_.globalMembraneVelocities(capsules_)
    );

    forAll(capsules_, ci)
    {
        vectorField& u = localVelocity_[ci];
        if (debug)
        {
            // Volume flux through the membrane of the two parts
            const capsuleMembrane::areaElements& e =
                capsules_[ci].membrane().coarseElements();
            scalar ql = 0, qg = 0;
            forAll(u, p)
            {
                ql += e.w[p]*(u[p] & e.n[p]);
                qg += e.w[p]*(ug[ci][p] & e.n[p]);
            }
            Info<< "capsuleCloud: " << capsules_[ci].name()
                << " volume flux of u_l " << ql << ", of u_g " << qg << endl;
        }
        u += ug[ci];
    }

    // Viscosity contrast: u_1 = u_l + u_g is the right-hand side of the
    // boundary-integral equation for the membrane velocity
    if (viscosityContrast::needed(capsules_))
    {
        clockValue clock(true);
        const restartedGMRES::result r =
            contrast_.solve(capsules_, localVelocity_);
        timings_.contrast += clock.elapsed();
        Info<< "viscosityContrast: GMRES " << r.iterations
            << " iterations, residual " << r.residual << endl;
        if (!r.converged || !std::isfinite(r.residual))
        {
            contrastProblem_ =
                "the boundary-integral equation of the viscosity contrast "
                "did not converge: residual " + Foam::name(r.residual)
              + " after " + Foam::name(label(r.iterations)) + " iterations"
                " (viscosityContrast: tolerance "
              + Foam::name(contrast_.tolerance()) + ", maxIterations "
              + Foam::name(contrast_.maxIterations()) + ")";
        }
    }

    forAll(capsules_, ci)
    {
        capsules_[ci].setVelocity
        (
            std::move(localVelocity_[ci]),
            settings_.volumeCorrection()
        );
    }
    localVelocity_.clear();
}


void Foam::capsuleCloud::move()
{
    clockValue clock(true);
    const Time& runTime = mesh_.time();
    const periodicLattice* lattice =
        freeSpace() ? nullptr : &coupling_.lattice();

    for (capsule& c : capsules_)
    {
        c.move
        (
            *timeScheme_,
            runTime.deltaTValue(),
            runTime.deltaT0Value(),
            settings_.volumeCorrection(),
            lattice
        );
    }

    ++stepIndex_;
    timings_.move += clock.elapsed();
}


void Foam::capsuleCloud::updateGlobalForcing()
{
    coupling_.update(capsules_);
}


void Foam::capsuleCloud::restoreLastGood()
{
    for (capsule& c : capsules_)
    {
        c.restoreLastGood();
    }
    --stepIndex_;
    computeForces();
    updateGlobalForcing();
}


Foam::scalar Foam::capsuleCloud::minPointSpacing() const
{
    // The spacing of the spectral representation: sqrt(area/points) (the
    // longitudinal spacing near the poles is no limit for spherical
    // harmonics, paper section 2.2)
    scalar ds = GREAT;
    for (const capsule& c : capsules_)
    {
        const capsuleMembrane& m = c.membrane();
        ds = min(ds, std::sqrt(m.measures().area/m.nPoints()));
    }
    return ds;
}


Foam::scalar Foam::capsuleCloud::stableTimeStep() const
{
    // A membrane mode of wavenumber k relaxes at the rate
    //     lambda(k) = (K k^2 + E_B k^4) (exp(-k^2/(4 xi^2))/(4 eta k) + m(k)),
    // the elastic and bending stiffness times the mobility of a sheet of
    // regularised Stokeslets and the mobility m(k) that the local operator
    // adds; K is the largest in-plane modulus (3 Es for neo-Hookean,
    // Es (1 + 2C) for Skalak).  AB2 and Euler are stable for lambda dt < 1
    // with k up to the grid's pi/ds (docs/coupling.md; the stability scan
    // of benchmarks/stability finds the limit 1 to 2 times this estimate).
    // The maximum over k is taken on nSamples points of (0, pi/ds]
    static constexpr label nSamples = 200;

    scalar lambdaMax = 0;
    const scalar xi = coupling_.kernel().xi();
    const localOperator& L = coupling_.ownSurfaceOperator();
    for (const capsule& c : capsules_)
    {
        const capsuleMembrane& m = c.membrane();
        const scalar K = max(m.law().Es(), m.law().arealModulus());
        // A viscosity ratio scales the mobility of the short modes by
        // 2/(1 + lambda) (the interface between eta and lambda eta)
        const scalar mobilityFactor = 2/(1 + c.viscosityRatio());
        const scalar EB = m.bendingModulus();
        const scalar kMax =
            constant::mathematical::pi
           /std::sqrt(m.measures().area/m.nPoints());
        for (label i = 1; i <= nSamples; ++i)
        {
            const scalar k = kMax*i/nSamples;
            const scalar lambda =
                (K*k*k + EB*k*k*k*k)
               *(
                    std::exp(-k*k/(4*xi*xi))/(4*eta_*k)
                  + L.correctionMobility(k)
                )
               *mobilityFactor;
            lambdaMax = max(lambdaMax, lambda);
        }
    }
    return lambdaMax > 0 ? 1/lambdaMax : GREAT;
}


void Foam::capsuleCloud::reportTimings(const scalar globalSolveTime)
{
    const stepTimings& t = timings_;
    const stepTimings& last = reported_;
    scalarList ms(11);
    ms[0] = t.membrane - last.membrane;
    ms[1] = t.local - last.local;
    ms[2] = t.spreading - last.spreading;
    ms[3] = t.wall - last.wall;
    ms[4] = t.interpolation - last.interpolation;
    ms[5] = globalSolveTime;
    ms[6] = t.output - last.output;
    ms[7] = t.checks - last.checks;
    ms[8] = t.contrast - last.contrast;
    ms[9] = t.move - last.move;
    ms[10] = stepClock_.elapsed();
    stepClock_.update();
    for (scalar& v : ms)
    {
        v *= 1e3;
    }

    static const char* names[11] =
    {
        "membrane", "local", "spreading", "wall", "interpolation",
        "global solve", "output", "checks", "contrast", "move", "step"
    };
    const auto print = [&](const scalarList& v)
    {
        forAll(v, i)
        {
            Info<< (i ? ", " : "") << names[i] << ' ' << v[i];
        }
        Info<< endl;
    };

    Info<< "Capsules: ms per part: ";
    print(ms);

    // In parallel the parts above are the master's, waits at the exchanges
    // included; each part's time on the slowest rank shows the imbalance
    if (Pstream::parRun())
    {
        scalarList slowest(ms);
        Pstream::listCombineGather(slowest, maxEqOp<scalar>());
        Info<< "Capsules: ms per part on the slowest rank: ";
        print(slowest);
        if (coupling_.rankWork().size())
        {
            Info<< "Capsules: work per rank in the local sum (kernel"
                << " evaluations):";
            for (const scalar w : coupling_.rankWork())
            {
                Info<< ' ' << w;
            }
            Info<< "; " << coupling_.movedCapsules() - reportedMoves_
                << " capsules changed rank" << endl;
            reportedMoves_ = coupling_.movedCapsules();

            // Each capsule's reference state on its owner alone
            labelList held(Pstream::nProcs(), Zero);
            for (const capsule& c : capsules_)
            {
                held[Pstream::myProcNo()] += c.membrane().holdsReference();
            }
            Pstream::listCombineGather(held, plusEqOp<label>());
            Info<< "Capsules: reference states held per rank:";
            for (const label h : held)
            {
                Info<< ' ' << h;
            }
            Info<< " of " << capsules_.size() << endl;

            // Each rank's sources: its points and their ghosts
            Info<< "Capsules: sources held per rank:";
            for (const label n : coupling_.sourcesHeld())
            {
                Info<< ' ' << n;
            }
            Info<< " of " << coupling_.sourcesUndivided()
                << " (points and images) on a rank that sums every pair"
                << endl;
        }
    }
    reported_ = timings_;
}


// ************************************************************************* //
