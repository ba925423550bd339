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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::stokesControl::store(const SolverPerformance<Type>& perf)
{
    // The largest initial residual over the solved components
    const scalar residual = cmptMax(perf.initialResidual());

    const word& name = perf.fieldName();
    if (!current_.found(name))
    {
        current_.set(name, residual);
    }
    if (iter_ == 1 && !first_.found(name))
    {
        first_.set(name, residual);
    }
}


// ************************************************************************* //
