/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Macro
    GGEM_PAIR_LOOP_CLONES

Description
    Marks a function whose loops over pairs vectorise (omp simd) to be
    compiled twice, for x86-64-v3 (AVX2: four doubles a vector instead of
    SSE2's two) and for the baseline; the loader picks the version the
    processor runs (GCC's target_clones, resolved once by an ifunc).  The
    binary stays portable and uses the wider vectors where they exist.
    Elsewhere (another compiler or processor) it is empty.

    The clones agree to round-off, not bitwise: the sums' terms are taken
    in another order, and the x86-64-v3 clone fuses multiply-adds (GCC's
    default contraction in C++).

\*---------------------------------------------------------------------------*/

#ifndef pairLoopClones_H
#define pairLoopClones_H

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
    #define GGEM_PAIR_LOOP_CLONES \
        __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
    #define GGEM_PAIR_LOOP_CLONES
#endif

#endif

// ************************************************************************* //
