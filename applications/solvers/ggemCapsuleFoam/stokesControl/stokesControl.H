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
    Foam::stokesControl

Description
    Iteration control of the global steady Stokes solve (paper step 2),
    run once per capsule time step: SIMPLE(C) iterations until the velocity
    changes by less than a fraction of its magnitude in one iteration,

    \f[
        \max_{cells} |\vec{U}^k - \vec{U}^{k-1}|
      < \epsilon \max_{cells} |\vec{U}^k|,
    \f]

    at least minIter and at most maxIter iterations; the first solve of a
    run (from the initial fields, or the restart's) to the tighter of
    tolerance and initialTolerance, in at most initialMaxIter.  Each solve
    starts from the previous solution (warm start), so that a small change
    of the forcing costs a few iterations; with extrapolationOrder q > 0 it
    starts from the polynomial extrapolation in time of the last q + 1
    solutions (Lagrange, any time steps), whose truncation error is of order
    q + 1 in the time step instead of first.  The extrapolation also
    amplifies the iteration errors of the solutions it combines, by the sum
    of its weights' magnitudes: 3 for q = 1 (weights 2, -1), 7 for q = 2
    (3, -3, 1) at equal steps; at the tolerances the tutorials use (1e-4 to
    1e-3) that amplification dominates, and q = 1 takes the fewest
    iterations (benchmarks/pareto).  The history is written with the fields
    (U_prevSolve, U_prevSolve2, uniform/prevSolveDeltaT) so that a restart
    starts its solves from the same guesses as the uninterrupted run.

    With andersonDepth m > 0 the iterations are accelerated by Anderson
    mixing of the last m iterates (andersonAcceleration), equivalent to
    GMRES for this linear problem.

    The criterion is on the velocity itself because OpenFOAM's normalised
    residuals are meaningless for a field that is zero up to round-off (the
    cross-stream velocity and the pressure of a channel flow): they stay of
    order one however converged the flow is.  They are logged all the same.

    Reads the SIMPLE dictionary of fvSolution:
    \verbatim
    SIMPLE
    {
        consistent                  yes;   // SIMPLEC
        nNonOrthogonalCorrectors    0;
        minIter                     1;
        maxIter                     1000;
        initialMaxIter              1000;  // the first solve of a run
        initialTolerance            1e-6;  // of the first solve (default)
        tolerance                   1e-8;  // epsilon above
        extrapolationOrder          1;     // 0 (default), 1 or 2
        andersonDepth               5;     // 0 (default): plain SIMPLEC
        pRefCell    0;      // closed domains only
        pRefValue   0;
    }
    \endverbatim

SourceFiles
    stokesControl.C

\*---------------------------------------------------------------------------*/

#ifndef stokesControl_H
#define stokesControl_H

#include "solutionControl.H"
#include "SolverPerformance.H"
#include "HashTable.H"
#include "volFields.H"
#include "autoPtr.H"
#include "PtrList.H"
#include "uniformDimensionedFields.H"
#include "clockValue.H"
#include "andersonAcceleration.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class stokesControl Declaration
\*---------------------------------------------------------------------------*/

class stokesControl
:
    public solutionControl
{
    // Private Data

        //- The velocity whose change decides convergence
        volVectorField& U_;

        //- The pressure
        volScalarField& p_;

        //- Degree of the extrapolation of the initial guess (0: none)
        label extrapolationOrder_;

        //- The solutions before the current one, newest first
        PtrList<volVectorField> Uhist_;
        PtrList<volScalarField> phist_;

        //- Time intervals: [0] from Uhist_[0] to U, [1] from Uhist_[1] to
        //  Uhist_[0]
        PtrList<uniformDimensionedScalarField> dtHist_;

        //- Number of solutions available (U and the valid history)
        label nValid_;

        //- Velocity and pressure at the start of the current iteration
        vectorField U0_;
        scalarField p0_;

        //- Anderson acceleration of the iterations (depth 0: none)
        label andersonDepth_;
        autoPtr<andersonAcceleration> anderson_;

        //- Convergence tolerance on the relative velocity change
        scalar tolerance_;

        //- Relative velocity change in the last iteration
        scalar change_;

        //- Fewest iterations per solve
        label minIter_;

        //- Most iterations per solve
        label maxIter_;

        //- Most iterations and the tolerance of the first solve of the run
        label initialMaxIter_;
        scalar initialTolerance_;

        //- Solves done in this run
        label nSolves_;

        //- The run continues from a written solution history
        bool restarted_;

        //- Iterations done in the current solve
        label iter_;

        //- Iterations done in all solves
        label totalIter_;

        //- Initial residual of each field in the current iteration
        HashTable<scalar> current_;

        //- Initial residual of each field in the first iteration
        HashTable<scalar> first_;

        //- Whether the last solve met the tolerances
        bool converged_;

        //- Wall-clock time of the last solve
        clockValue startTime_;
        scalar lastSolveTime_;


    // Private Member Functions

        //- IOobject of the k-th previous solution of a field (k = 0, 1)
        IOobject prevIO(const regIOobject& field, const label k) const;

        //- Extrapolate U and p by dt from the last solution; shift the
        //  history
        void extrapolate(const scalar dt);

        //- The first solve of a run that starts from initial fields
        bool initialSolve() const
        {
            return nSolves_ == 0 && !restarted_;
        }

        //- No copy construct
        stokesControl(const stokesControl&) = delete;

        //- No copy assignment
        void operator=(const stokesControl&) = delete;


protected:

        //- Read controls from fvSolution
        virtual bool read();

        //- True if the last iteration changed U by less than the tolerance
        virtual bool criteriaSatisfied();


public:

    //- Runtime type information
    TypeName("stokesControl");


    // Constructors

        //- Construct from the velocity, the pressure and the fvSolution
        //  sub-dictionary name
        stokesControl
        (
            volVectorField& U,
            volScalarField& p,
            const word& dictName = "SIMPLE"
        );


    //- Destructor
    virtual ~stokesControl() = default;


    // Member Functions

        //- Begin one global solve, the state dt after the last solved one
        //  (and extrapolate the initial guess by dt)
        void start(const scalar dt);

        //- Begin one global solve a time step after the last
        void start()
        {
            start(U_.time().deltaTValue());
        }

        //- True while another iteration of the current solve is needed;
        //- reports the solve when it ends
        virtual bool loop();

        //- Record the solver performance of the first solve of a field in
        //- the current iteration (for the log)
        template<class Type>
        void store(const SolverPerformance<Type>& perf);

        //- Iterations of the last (or current) solve
        label nIter() const
        {
            return iter_;
        }

        //- Iterations of all solves so far
        label totalIter() const
        {
            return totalIter_;
        }

        //- Relative velocity change of the last iteration
        scalar change() const
        {
            return change_;
        }

        //- Did the last solve meet the tolerance
        bool converged() const
        {
            return converged_;
        }

        //- Wall-clock seconds of the last solve
        scalar lastSolveTime() const
        {
            return lastSolveTime_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "stokesControlTemplates.C"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
