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
    Foam::surfaceProjection

Description
    The closest point y of a spherical-harmonic surface X(theta, phi) to a
    point x nearby, with the surface's normal there and a vector density
    d (given at the grid points, expanded to the same degree) evaluated at
    y: what a near-surface correction of a layer potential needs at a
    target off the surface (ggemCoupling: other membranes, wall faces).

    Found by Newton's method on |x - X(theta, phi)|^2/2 from the nearest
    grid point,

    \f[
        \left(a_\alpha\cdot a_\beta - (x - X)\cdot\partial_{\alpha\beta}X
        \right)\delta^\beta = a_\alpha\cdot(x - X),
        \qquad a_\alpha = \partial_\alpha X
    \f]

    (Gauss-Newton where that matrix is not positive), the step in space
    limited to the grid spacing; converged when the step is 1e-9 of the
    surface's size.  The (theta, phi) chart is singular at its poles, so
    the surface and the density are also expanded in a second chart, the
    parameter sphere turned by 90 degrees about y (a rotation keeps each
    degree: exact; one square block per degree applied per surface, the
    blocks made once per transform); a start within 45 degrees
    of a pole uses it.  Exact for any smooth shape of the expansion
    (spectral in the degree), not a grid-point or tangent-plane
    approximation.

SourceFiles
    surfaceProjection.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceProjection_H
#define surfaceProjection_H

#include "sphericalHarmonicTransform.H"
#include "pointField.H"
#include "boundBox.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class surfaceProjection Declaration
\*---------------------------------------------------------------------------*/

class surfaceProjection
{
public:

    //- The closest point of the surface to a target
    struct foot
    {
        point y;                    //!< the closest point
        vector n;                   //!< outward unit normal at y
        vector density;             //!< the density at y
        scalar distance;            //!< |x - y|
        bool converged;             //!< Gauss-Newton met its tolerance
        label iterations;           //!< its steps (0: out of reach)
    };


private:

    // Private Data

        //- Degree bound and grid
        int L_, nLat_, nLon_;

        //- Colatitudes and longitudes of the grid
        std::vector<double> theta_, phi_;

        //- Coefficients of x, y, z and of the density's three components,
        //  in the grid's chart [0] and the turned one [1]
        std::vector<double> position_[2], density_[2];

        //- Grid points (the starts) and their outward normals
        pointField points_;
        vectorField normals_;

        //- Centre and radius of the sphere about the centre holding the
        //  surface
        point centre_;
        scalar radius_;

        //- Largest grid spacing
        scalar spacing_;


    // Private Member Functions

        //- X, its tangents and second derivatives at (theta, phi) of a
        //  chart
        void evaluate
        (
            const int chart,
            const double theta,
            const double phi,
            vector X[6]
        ) const;


public:

    // Constructors

        //- Construct from the transform of degree < L, the coefficients of
        //  the surface (three fields of L^2), and the grid points' outward
        //  normals and density values
        surfaceProjection
        (
            const sphericalHarmonicTransform& sht,
            const std::vector<double>& coeffs,
            const UList<vector>& normals,
            const UList<vector>& density
        );


    // Member Functions

        //- Centre of the bounding sphere
        const point& centre() const
        {
            return centre_;
        }

        //- Radius of the bounding sphere
        scalar radius() const
        {
            return radius_;
        }

        //- The closest point to x; where no point of the surface can be
        //  within 'within' of x (its nearest grid point farther than
        //  within + the grid spacing) the nearest grid point, unrefined
        //  (distance > within, converged false)
        foot nearest(const point& x, const scalar within = GREAT) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
