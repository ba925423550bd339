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
    Foam::membraneVTKWriter

Group
    grpCapsuleMembrane

Description
    Writes a capsule membrane as VTK XML polydata (.vtp) for ParaView: the
    de-aliasing (M x 2M) grid plus the two poles, triangulated (quads split
    along a diagonal between neighbouring latitudes, fans at the poles),
    with the point data of the last force evaluation:

        forceDensity    force on the fluid per unit area (vector)
        tension1/2      principal tensions (largest, smallest)
        dilation        local area ratio J_s
        meanCurvature   (1/R on a sphere)
        normal          outward unit normal of the spectral surface (its
                        normal and tangential load: forceDensity & normal)

    Positions at the poles are exact (spectral synthesis); point data there
    are the average over the nearest latitude (display only; the normal's
    direction).  A time series
    is kept in a ParaView '.series' file (JSON), rewritten atomically.

SourceFiles
    membraneVTKWriter.C

\*---------------------------------------------------------------------------*/

#ifndef membraneVTKWriter_H
#define membraneVTKWriter_H

#include "capsuleMembrane.H"
#include "fileName.H"
#include "DynamicList.H"
#include "Tuple2.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class membraneVTKWriter Declaration
\*---------------------------------------------------------------------------*/

class membraneVTKWriter
{
    // Private Data

        //- The .series file
        fileName seriesFile_;

        //- Entries of the series: file name (relative) and time
        DynamicList<Tuple2<fileName, scalar>> entries_;


public:

    // Constructors

        //- Construct for a series file (e.g. VTK/capsule0.vtp.series);
        //  reads the entries already in it (restart)
        explicit membraneVTKWriter(const fileName& seriesFile);


    // Member Functions

        //- Write one membrane to a .vtp file (no series entry)
        static void write
        (
            const capsuleMembrane& membrane,
            const fileName& vtpFile,
            const scalar time = 0
        );

        //- Write a .vtp next to the series file and add it to the series,
        //  replacing entries at or after this time (restart)
        void append
        (
            const capsuleMembrane& membrane,
            const word& name,
            const scalar time
        );

        //- Entries of the series
        const DynamicList<Tuple2<fileName, scalar>>& entries() const
        {
            return entries_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
