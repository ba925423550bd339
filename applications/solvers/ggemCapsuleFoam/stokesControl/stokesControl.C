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

#include "stokesControl.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(stokesControl, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::stokesControl::prevIO
(
    const regIOobject& field,
    const label k
) const
{
    // Written with the fields, so that a restart extrapolates as the
    // uninterrupted run does
    return IOobject
    (
        field.name() + (k == 0 ? "_prevSolve" : "_prevSolve2"),
        field.time().timeName(),
        field.db(),
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    );
}


void Foam::stokesControl::extrapolate(const scalar dt)
{
    // Lagrange weights of the solutions at 0, -dt0, -dt0 - dt1 (relative to
    // the current one) for the value at +dt
    const label q = min(extrapolationOrder_, nValid_ - 1);
    if (q > 0)
    {
        scalarList tau(q + 1, scalar(0));
        for (label j = 1; j <= q; ++j)
        {
            tau[j] = tau[j - 1] - dtHist_[j - 1].value();
        }
        scalarList w(q + 1, scalar(1));
        forAll(w, j)
        {
            forAll(tau, k)
            {
                if (k != j)
                {
                    w[j] *= (dt - tau[k])/(tau[j] - tau[k]);
                }
            }
        }

        const volVectorField U0(U_);
        const volScalarField p0(p_);
        U_ = w[0]*U0;
        p_ = w[0]*p0;
        for (label j = 1; j <= q; ++j)
        {
            U_ += w[j]*Uhist_[j - 1];
            p_ += w[j]*phist_[j - 1];
        }

        // Shift the history: the current solution becomes the newest
        for (label k = Uhist_.size() - 1; k > 0; --k)
        {
            Uhist_[k] = Uhist_[k - 1];
            phist_[k] = phist_[k - 1];
            dtHist_[k].value() = dtHist_[k - 1].value();
        }
        Uhist_[0] = U0;
        phist_[0] = p0;
    }
    else if (nValid_ >= 1)
    {
        for (label k = Uhist_.size() - 1; k > 0; --k)
        {
            Uhist_[k] = Uhist_[k - 1];
            phist_[k] = phist_[k - 1];
            dtHist_[k].value() = dtHist_[k - 1].value();
        }
        Uhist_[0] = U_;
        phist_[0] = p_;
    }
    dtHist_[0].value() = dt;
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

bool Foam::stokesControl::read()
{
    solutionControl::read(true);

    const dictionary solutionDict(this->dict());

    tolerance_ = solutionDict.get<scalar>("tolerance");
    extrapolationOrder_ =
        solutionDict.getOrDefault<label>("extrapolationOrder", 0);
    if (extrapolationOrder_ < 0 || extrapolationOrder_ > 2)
    {
        FatalIOErrorInFunction(mesh_.solutionDict())
            << "SIMPLE: extrapolationOrder must be 0, 1 or 2, got "
            << extrapolationOrder_ << exit(FatalIOError);
    }
    andersonDepth_ = solutionDict.getOrDefault<label>("andersonDepth", 0);
    if (andersonDepth_ < 0 || andersonDepth_ > 10)
    {
        FatalIOErrorInFunction(mesh_.solutionDict())
            << "SIMPLE: andersonDepth must be in [0, 10], got "
            << andersonDepth_ << exit(FatalIOError);
    }
    minIter_ = solutionDict.getOrDefault<label>("minIter", 1);
    maxIter_ = solutionDict.getOrDefault<label>("maxIter", 1000);
    initialMaxIter_ =
        solutionDict.getOrDefault<label>("initialMaxIter", max(maxIter_, 1000));
    initialTolerance_ =
        min(tolerance_, solutionDict.getOrDefault<scalar>("initialTolerance", 1e-6));

    if (tolerance_ <= 0 || tolerance_ >= 1)
    {
        FatalIOErrorInFunction(mesh_.solutionDict())
            << "SIMPLE: tolerance (relative velocity change per iteration) "
            << "must be in (0, 1), got " << tolerance_ << exit(FatalIOError);
    }

    if (minIter_ < 1 || maxIter_ < minIter_ || initialMaxIter_ < minIter_)
    {
        FatalIOErrorInFunction(mesh_.solutionDict())
            << "SIMPLE: need 1 <= minIter <= maxIter, got minIter "
            << minIter_ << ", maxIter " << maxIter_ << exit(FatalIOError);
    }

    return true;
}


bool Foam::stokesControl::criteriaSatisfied()
{
    const scalar scale = gMax(mag(U_.primitiveField())());
    const scalar dU = gMax(mag(U_.primitiveField() - U0_)());

    change_ = dU/max(scale, VSMALL);

    return change_ < (initialSolve() ? initialTolerance_ : tolerance_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::stokesControl::stokesControl
(
    volVectorField& U,
    volScalarField& p,
    const word& dictName
)
:
    solutionControl(const_cast<fvMesh&>(U.mesh()), dictName),
    U_(U),
    p_(p),
    extrapolationOrder_(0),
    Uhist_(),
    phist_(),
    dtHist_(),
    nValid_(0),
    U0_(U.primitiveField()),
    p0_(p.primitiveField()),
    andersonDepth_(0),
    anderson_(),
    tolerance_(1e-8),
    change_(GREAT),
    minIter_(1),
    maxIter_(1000),
    initialMaxIter_(1000),
    initialTolerance_(1e-6),
    nSolves_(0),
    restarted_(false),
    iter_(0),
    totalIter_(0),
    current_(),
    first_(),
    converged_(false),
    startTime_(),
    lastSolveTime_(0)
{
    read();

    // The history of solutions, read back at a restart (then the first
    // solve continues the interrupted run's sequence)
    if (extrapolationOrder_ > 0)
    {
        const label n = extrapolationOrder_;
        Uhist_.setSize(n);
        phist_.setSize(n);
        dtHist_.setSize(n);
        bool complete = true;
        for (label k = 0; k < n; ++k)
        {
            IOobject Uio(prevIO(U_, k));
            const bool found = complete && Uio.typeHeaderOk<volVectorField>(true);
            complete = found;
            Uhist_.set
            (
                k,
                found
              ? new volVectorField(Uio, U.mesh())
              : new volVectorField(Uio, U_)
            );
            phist_.set
            (
                k,
                found
              ? new volScalarField(prevIO(p_, k), p_.mesh())
              : new volScalarField(prevIO(p_, k), p_)
            );
            dtHist_.set
            (
                k,
                new uniformDimensionedScalarField
                (
                    IOobject
                    (
                        k == 0 ? "prevSolveDeltaT" : "prevSolveDeltaT2",
                        U.time().timeName(),
                        "uniform",
                        U.db(),
                        found ? IOobject::MUST_READ : IOobject::NO_READ,
                        IOobject::AUTO_WRITE
                    ),
                    dimensionedScalar("deltaT", dimTime, U.time().deltaTValue())
                )
            );
            if (found)
            {
                // The current U and this history entry are solutions
                nValid_ = k + 2;
                restarted_ = true;
            }
        }

        // A history that stops short (a run killed while writing this time)
        // would not continue the same trajectory
        if (restarted_ && nValid_ < n + 1 && U.time().timeIndex() > 0)
        {
            IOobject io(prevIO(U_, nValid_ - 1));
            FatalErrorInFunction
                << "incomplete write time " << U.time().timeName() << ": "
                << io.objectPath() << " is missing (a run killed while "
                << "writing?): start from an earlier write time "
                << "(startFrom startTime; startTime <time>;)"
                << exit(FatalError);
        }
    }

    Info<< nl << algorithmName_ << ": global Stokes solve of "
        << minIter_ << " to " << maxIter_
        << (consistent_ ? " SIMPLEC" : " SIMPLE")
        << " iterations," << nl
        << "    until max|U - U_previous| < " << tolerance_ << " max|U|"
        << (extrapolationOrder_ > 0 ? ", from the extrapolation in time" : "")
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::stokesControl::start(const scalar dt)
{
    read();

    if (extrapolationOrder_ > 0)
    {
        extrapolate(dt);
    }

    iter_ = 0;
    current_.clear();
    first_.clear();
    converged_ = false;
    change_ = GREAT;
    startTime_.update();
}


bool Foam::stokesControl::loop()
{
    if (iter_ > 0)
    {
        converged_ = criteriaSatisfied();

        if (debug)
        {
            Info<< algorithmName_ << ": iteration " << iter_
                << ", dU/U " << change_ << endl;
        }

        const label maxIter = (initialSolve() ? initialMaxIter_ : maxIter_);
        if ((converged_ && iter_ >= minIter_) || iter_ >= maxIter)
        {
            lastSolveTime_ = startTime_.elapsed();
            nValid_ = min(nValid_ + 1, extrapolationOrder_ + 1);
            ++nSolves_;

            Info<< algorithmName_ << ": " << iter_ << " iterations, dU/U "
                << change_ << ", initial residuals";
            forAllConstIters(current_, iter)
            {
                Info<< ' ' << iter.key() << ' '
                    << first_.lookup(iter.key(), iter.val())
                    << " -> " << iter.val();
            }
            Info<< (converged_ ? " (converged)" : " (NOT converged)")
                << ", " << lastSolveTime_ << " s" << endl;

            return false;
        }

        if (andersonDepth_ > 0)
        {
            if (!anderson_.valid())
            {
                anderson_.reset(new andersonAcceleration(andersonDepth_, U_.mesh()));
            }
            anderson_->update(U0_, p0_, U_, p_);
        }
    }
    else if (anderson_.valid())
    {
        anderson_->reset();
    }

    U0_ = U_.primitiveField();
    p0_ = p_.primitiveField();
    current_.clear();
    ++iter_;
    ++totalIter_;

    return true;
}


// ************************************************************************* //
