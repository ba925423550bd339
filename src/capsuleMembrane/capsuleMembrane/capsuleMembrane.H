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
    Foam::capsuleMembrane

Group
    grpCapsuleMembrane

Description
    The elastic membrane of one capsule (paper section 2.2, after Zhao et
    al. 2010): a closed surface x(theta, phi) stored as spherical-harmonic
    coefficients of degree < N, loaded by a hyperelastic law (membraneLaw)
    and a linear isotropic bending moment.

    The membrane points are the N x 2N grid (Gauss-Legendre colatitudes,
    equispaced longitudes); the forces are computed on a finer M x 2M grid
    (de-aliasing) and truncated back to degree < N.  The force density that
    the membrane exerts on the fluid (minus the load f of eqs. 11-12) is

    \f[
        \vec{F} = \nabla_s\cdot\left(\tau^{\alpha\beta}\vec{a}_\alpha
            \vec{a}_\beta + Q^\alpha\vec{a}_\alpha\vec{n}\right)
        = \nabla_s\cdot\boldsymbol{\tau} + (Q^\alpha_{|\alpha})\,\vec{n}
          - b^\beta_\alpha Q^\alpha\vec{a}_\beta,
    \f]

    with the tension tau of eq. (9), the bending moment
    \f$M^\alpha_\beta = -E_B(b^\alpha_\beta - B^\alpha_\beta)\f$ about the
    reference curvature B and the transverse shear
    \f$Q^\beta = M^{\alpha\beta}_{|\alpha}\f$ of eq. (10).  The balance
    of moments about the normal adds to tau the antisymmetric part
    \f$-\mathrm{skew}(\mathbf{M}\cdot\mathbf{b})\f$, zero on a sphere's
    reference, without which the load of any other reference shape carries
    a net torque (2e-3 of its magnitude on a spheroid).  Surface
    divergences are taken of Cartesian tensor fields, which are smooth on
    the sphere: \f$\nabla_s\cdot\mathbf{T} = \vec{a}^\alpha\cdot
    \partial_\alpha\mathbf{T}\f$, the derivatives by spherical harmonics.
    A sphere of radius R under isotropic tension T gives F = -(2T/R) n,
    inward (Laplace).  No bending term is computed when E_B = 0.

    Point forces: f_p = w_p (F J)_p on the N grid, (F J) truncated to
    degree < N, so that sum_p f_p = int F dA and sum_p f_p.dx_p =
    int F.dx dA exactly for any displacement dx of degree < N.

    See docs/membrane.md for the equations and their derivations.

Usage
    In the capsule's dictionary:
    \verbatim
    N               16;         // degree < N (4 <= N <= 64)
    M               32;         // de-aliasing grid, M >= N (default 2N)
    law             neoHookean; // or Skalak (then also C)
    Es              1;          // surface shear modulus
    bendingModulus  0;          // E_B
    inflation       0;          // initial radius / reference radius - 1
    orientation     (0 0 1);    // optional: the shape's z axis points along it
    filterStrength  0;          // exponential filter of the positions
    filterOrder     16;
    referenceShape  { type sphere; radius 1; }
    \endverbatim

SourceFiles
    capsuleMembrane.C
    capsuleMembraneForces.C

\*---------------------------------------------------------------------------*/

#ifndef capsuleMembrane_H
#define capsuleMembrane_H

#include "sphericalHarmonicTransform.H"
#include "surfaceGeometry.H"
#include "membraneLaw.H"
#include "referenceShape.H"
#include "vectorField.H"
#include "pointField.H"

#include <memory>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class capsuleMembrane Declaration
\*---------------------------------------------------------------------------*/

class capsuleMembrane
{
public:

    //- Extremes of the last force evaluation (fine grid)
    struct diagnostics
    {
        scalar maxTension = 0;          //!< largest principal tension
        scalar minTension = 0;          //!< smallest principal tension
        scalar maxDilation = 1;         //!< largest local area ratio J_s
        scalar minDilation = 1;         //!< smallest local area ratio
        scalar maxForceDensity = 0;     //!< largest |F| (coarse grid)
    };

    //- Point data of the last force evaluation on the fine grid (output)
    struct surfaceFields
    {
        std::vector<vector> force;      //!< force density on the fluid
        std::vector<scalar> T1, T2;     //!< principal tensions
        std::vector<scalar> dilation;   //!< local area ratio J_s
        std::vector<scalar> meanCurvature;
        std::vector<vector> normal;     //!< outward unit normal
    };

    //- The fine grid's integrals of the current shape: what most users
    //  of the fine geometry need, a few numbers instead of the grid
    struct shapeMeasures
    {
        scalar area;                    //!< surface area
        scalar volume;                  //!< enclosed volume
        vector centroid;                //!< centroid of the volume
        symmTensor secondMoment;        //!< int_V (x - c)(x - c) dV
        label folded;                   //!< first point with J <= 0 or
                                        //!< not finite (-1: none)
        point foldedPoint;              //!< its position
    };

    //- The coarse grid's quadrature weights, area elements and unit
    //  normals: what most users of the coarse geometry need, 7 numbers
    //  per point where the geometry holds 30
    struct areaElements
    {
        scalarField w;                  //!< quadrature weight
        scalarField J;                  //!< |a1 x a2|/sin(theta)
        vectorField n;                  //!< outward unit normal
    };

    //- Supported degree bounds
    static const label minN = 4;
    static const label maxN = 64;


private:

    // Private Data

        //- Degree bound of the membrane and of the de-aliasing grid
        label N_, M_;

        //- Transforms of degree < N and < M (shared between capsules)
        std::shared_ptr<const sphericalHarmonicTransform> coarse_, fine_;

        //- Hyperelastic law
        autoPtr<membraneLaw> law_;

        //- Bending modulus E_B
        scalar EB_;

        //- Filter factors per degree applied to the positions (empty: none)
        std::vector<double> filter_;

        //- Reference state at the fine grid points, built from the
        //  reference coefficients when first needed (releaseReference drops
        //  it: in parallel only the capsule's owner needs it)
        struct referencePoint
        {
            scalar Gu11, Gu12, Gu22;    //!< inverse metric A^ab
            scalar det;                 //!< |A_ab|
            scalar B11, B12, B21, B22;  //!< mixed curvature B^a_b
            scalar J;                   //!< reference area element J_0
        };
        mutable std::vector<referencePoint> ref_;

        //- Coefficients of the reference shape (3 N^2)
        std::vector<double> refCoeffs_;

        //- Reference area and volume
        scalar refArea_, refVolume_;

        //- Current coefficients of x, y, z (3 N^2)
        std::vector<double> coeffs_;

        //- Results of the last force evaluation
        vectorField pointForces_;
        vectorField forceDensity_;
        diagnostics diag_;

        //- The parts of the last force evaluation (fineFields evaluates
        //  the same)
        bool fieldsElastic_;
        bool fieldsBending_;

        //- The coarse grid's weights, area elements and normals of the
        //  current coefficients, built at the first use after a change
        mutable std::unique_ptr<areaElements> coarseElements_;

        //- The fine grid's integrals of the current coefficients, built at
        //  the first use after a change
        mutable std::unique_ptr<shapeMeasures> measures_;

        //- The strain energy of the current coefficients (valid: computed)
        mutable scalar strainEnergy_;
        mutable bool strainEnergyValid_;


    // Private Member Functions

        //- The forces on the fluid of the current shape (computeForces)
        void evaluateForces
        (
            const bool elastic,
            const bool bending,
            vectorField& pointForces,
            vectorField& forceDensity,
            diagnostics& diag,
            surfaceFields& fields
        ) const;

        //- Shared transform of degree < L
        static std::shared_ptr<const sphericalHarmonicTransform>
        transform(const label L);

        //- Set the reference shape: its coefficients, area and volume
        void setReference(const std::vector<double>& refCoeffs);

        //- The reference state at the fine grid points (built if released)
        const std::vector<referencePoint>& reference() const;

        //- Coefficients of centre + scale R.shape(theta, phi), degree < N
        std::vector<double> shapeCoefficients
        (
            const referenceShape& shape,
            const scalar scale,
            const point& centre,
            const tensor& rotation = tensor::I
        ) const;

        //- Check N, M
        void checkDegrees() const;

        //- Drop the cached geometry (the coefficients changed)
        void clearGeometry();

        //- The strain energy int W dA_0 of a fine-grid geometry
        scalar strainEnergy(const surfaceGeometry& geo) const;


public:

    // Constructors

        //- Construct from the capsule's dictionary and its centre
        capsuleMembrane(const dictionary& dict, const point& centre);

        //- Construct from components
        capsuleMembrane
        (
            const label N,
            const label M,
            const membraneLaw& law,
            const scalar bendingModulus,
            const referenceShape& shape,
            const point& centre,
            const scalar inflation = 0
        );

        //- Copy construct
        capsuleMembrane(const capsuleMembrane& cm);


    //- Destructor
    ~capsuleMembrane() = default;


    // Member Functions

        // Access

            label N() const
            {
                return N_;
            }

            label M() const
            {
                return M_;
            }

            //- Number of membrane points, N x 2N
            label nPoints() const
            {
                return coarse_->nPoints();
            }

            const sphericalHarmonicTransform& coarseTransform() const
            {
                return *coarse_;
            }

            const sphericalHarmonicTransform& fineTransform() const
            {
                return *fine_;
            }

            const membraneLaw& law() const
            {
                return *law_;
            }

            scalar bendingModulus() const
            {
                return EB_;
            }

            //- Coefficients of x, y, z (3 N^2, field-major)
            const std::vector<double>& coefficients() const
            {
                return coeffs_;
            }

            //- Set the coefficients (e.g. at restart)
            void setCoefficients(const std::vector<double>& c);


        // Positions

            //- Membrane points (N x 2N grid, latitude-major)
            tmp<pointField> points() const;

            //- Set the membrane from its points: analysis onto degree < N,
            //  then the filter if any
            void setPoints(const pointField& x);

            //- Set the exponential filter of the positions (strength 0: none)
            void setFilter(const scalar strength, const label order);


        // Mechanics

            //- Compute the forces on the fluid (optionally only the elastic
            //  or only the bending part)
            void computeForces
            (
                const bool elastic = true,
                const bool bending = true
            );

            //- Point forces on the fluid at the membrane points (last
            //  computeForces)
            const vectorField& pointForces() const
            {
                return pointForces_;
            }

            //- Force density on the fluid per unit area at the points
            const vectorField& forceDensity() const
            {
                return forceDensity_;
            }

            //- Add external point forces (contact, an imposed force) to
            //  those of the last computeForces, and their density
            void addPointForces(const vectorField& F);

            //- A field v at the membrane points with each degree n < N of
            //  its spherical-harmonic expansion (per Cartesian component)
            //  scaled by factor[n]
            tmp<vectorField> filtered
            (
                const UList<vector>& v,
                const std::vector<double>& factor
            ) const;

            //- Extremes of the last force evaluation
            const diagnostics& diag() const
            {
                return diag_;
            }

            //- Point data of the last force evaluation on the fine grid,
            //  evaluated at each call (the evaluation again, for its
            //  fields: 64 kB at M 24 that only the output needs, not kept)
            surfaceFields fineFields() const;

            //- Take the results of computeForces from another copy of
            //  this membrane (the rank that owns it in parallel): the
            //  point forces, their density and the diagnostics
            void setForces
            (
                const UList<vector>& pointForces,
                const UList<vector>& forceDensity,
                const diagnostics& diag,
                const bool elastic = true,
                const bool bending = true
            );

            //- Total elastic strain energy, int W dA_0 (cached until the
            //  coefficients change)
            scalar strainEnergy() const;

            //- Drop the reference state at the fine grid points (83 kB at
            //  M 24), which only the force evaluation and the strain
            //  energy need: rebuilt bitwise from the reference coefficients
            //  when next needed.  A rank that does not own the capsule
            //  does not keep it
            void releaseReference() const;

            //- Whether the reference state at the fine grid points is held
            bool holdsReference() const
            {
                return !ref_.empty();
            }


        // Shape

            //- Geometry of the current surface on the fine grid, built at
            //  each call (34 numbers per fine point: where only its
            //  integrals are needed, measures() keeps them instead)
            surfaceGeometry geometry(const bool curvature = false) const;

            //- Geometry (no curvature) at the membrane points, built at
            //  each call (where only the weights, area elements and
            //  normals are needed, coarseElements() keeps them instead)
            surfaceGeometry coarseGeometry() const;

            //- The weights, area elements and normals at the membrane
            //  points, cached until the coefficients change
            const areaElements& coarseElements() const;

            //- The fine grid's integrals (area, volume, centroid, second
            //  moment, first folded point; the strain energy too while the
            //  reference state is held), cached until the coefficients
            //  change
            const shapeMeasures& measures() const;

            scalar referenceArea() const
            {
                return refArea_;
            }

            scalar referenceVolume() const
            {
                return refVolume_;
            }


        // Write

            //- Write the settings (not the state) in dictionary form
            void writeSettings(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
