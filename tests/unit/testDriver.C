/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Application
    ggemUnitTests

Description
    Unit tests of the numerical kernels (Catch2 v2).  OpenFOAM's fatal
    errors are thrown as exceptions, so that bad input can be tested as a
    thrown Foam::error.

    Run all: ggemUnitTests;  one topic: ggemUnitTests "[transforms]";
    list: ggemUnitTests --list-tests.

\*---------------------------------------------------------------------------*/

#define CATCH_CONFIG_RUNNER
#include "catch2/catch.hpp"

#include "error.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char* argv[])
{
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();

    return Catch::Session().run(argc, argv);
}


// ************************************************************************* //
