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

Foam::IOobject Foam::stokesControl::prevIO(const regIOobject& field) const
{
    // Written with the fields, so that a restart extrapolates as the
    // uninterrupted run does
    return IOobject
    (
        field.name() + "_prevSolve",
        field.time().timeName(),
        field.db(),
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    );
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

bool Foam::stokesControl::read()
{
    solutionControl::read(true);

    const dictionary solutionDict(this->dict());

    tolerance_ = solutionDict.get<scalar>("tolerance");
    extrapolate_ = solutionDict.getOrDefault<bool>("extrapolate", false);
    minIter_ = solutionDict.getOrDefault<label>("minIter", 1);
    maxIter_ = solutionDict.getOrDefault<label>("maxIter", 1000);

    if (tolerance_ <= 0 || tolerance_ >= 1)
    {
        FatalIOErrorInFunction(mesh_.solutionDict())
            << "SIMPLE: tolerance (relative velocity change per iteration) "
            << "must be in (0, 1), got " << tolerance_ << exit(FatalIOError);
    }

    if (minIter_ < 1 || maxIter_ < minIter_)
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

    return change_ < tolerance_;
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
    extrapolate_(false),
    Uprev_(),
    pprev_(),
    nSolves_(0),
    U0_(U.primitiveField()),
    tolerance_(1e-8),
    change_(GREAT),
    minIter_(1),
    maxIter_(1000),
    iter_(0),
    totalIter_(0),
    current_(),
    first_(),
    converged_(false),
    startTime_(),
    lastSolveTime_(0)
{
    read();

    // The previous solution written at the start time (restart)
    if (extrapolate_)
    {
        IOobject io(prevIO(U_));
        if (io.typeHeaderOk<volVectorField>(true))
        {
            Uprev_.reset(new volVectorField(io, U.mesh()));
            pprev_.reset(new volScalarField(prevIO(p_), p_.mesh()));
            nSolves_ = 2;
        }
    }

    Info<< nl << algorithmName_ << ": global Stokes solve of "
        << minIter_ << " to " << maxIter_
        << (consistent_ ? " SIMPLEC" : " SIMPLE")
        << " iterations," << nl
        << "    until max|U - U_previous| < " << tolerance_ << " max|U|"
        << (extrapolate_ ? ", from the extrapolation of the last two" : "")
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::stokesControl::start()
{
    read();

    if (extrapolate_)
    {
        // U is the solution of the last solve, Uprev that of the one before
        // (the first solve starts from the initial fields, which are no
        // solution: extrapolate from the third solve on)
        const Time& runTime = U_.time();
        if (Uprev_.valid() && nSolves_ >= 2)
        {
            // U + (dt/dt0)(U - U_prev): second-order initial guess
            const scalar r = runTime.deltaTValue()/runTime.deltaT0Value();
            const volVectorField U0(U_);
            const volScalarField p0(p_);
            U_ += r*(U0 - Uprev_());
            p_ += r*(p0 - pprev_());
            Uprev_() = U0;
            pprev_() = p0;
        }
        else if (Uprev_.valid())
        {
            Uprev_() = U_;
            pprev_() = p_;
        }
        else
        {
            Uprev_.reset(new volVectorField(prevIO(U_), U_));
            pprev_.reset(new volScalarField(prevIO(p_), p_));
        }
    }
    ++nSolves_;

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

        if ((converged_ && iter_ >= minIter_) || iter_ >= maxIter_)
        {
            lastSolveTime_ = startTime_.elapsed();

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
    }

    U0_ = U_.primitiveField();
    current_.clear();
    ++iter_;
    ++totalIter_;

    return true;
}


// ************************************************************************* //
