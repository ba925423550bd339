/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ggemCapsuleFoam: capsules in microchannels by
   \\    /   O peration     | the General Geometry Ewald-like Method
    \\  /    A nd           |
     \\/     M anipulation  | An extension of OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of ggemCapsuleFoam, distributed under GPL-3.0-or-later.

Description
    The boundary correction u_g = u_wall - u_l: the local velocity at the
    face centres of the corrected patches, with the near-surface
    correction at the faces within a few 1/xi of a membrane.

\*---------------------------------------------------------------------------*/

#include "ggemCoupling.H"
#include "localPairSum.H"
#include "ggemCorrectedBoundary.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace
{
    //- Add the flux and the area of the faces where the correction acts
    void addFlux
    (
        const Foam::fvPatch& p,
        const Foam::vectorField& u,
        Foam::scalar& flux,
        Foam::scalar& area
    )
    {
        const Foam::vectorField& Sf = p.Sf();
        forAll(u, facei)
        {
            if (Foam::magSqr(u[facei]) > 0)
            {
                flux += u[facei] & Sf[facei];
                area += p.magSf()[facei];
            }
        }
    }
}


void Foam::ggemCoupling::computeWallCorrections() const
{
    clockValue clock(true);

    const fvBoundaryMesh& bm = mesh_.boundary();
    const volVectorField::Boundary& Ub = U_.boundaryField();

    boundBox reach(sourceBounds_);
    reach.min() -= vector::uniform(kernel_.cutoff());
    reach.max() += vector::uniform(kernel_.cutoff());

    const screenedStokeslet& G = kernel_;
    bool closed = true;
    scalar flux = 0;
    scalar area = 0;

    // The membranes' double layers (viscosity contrast) reach every
    // corrected face: the flow outside is u_l + sum (1 - lambda)/2 W[u].
    // One evaluation at the faces of all the corrected patches
    labelList contrastStart(bm.size(), -1);
    vectorField contrastU;
    if (contrast_ && capsules_ && viscosityContrast::needed(*capsules_))
    {
        DynamicList<point> faces;
        forAll(bm, patchi)
        {
            if (isA<ggemCorrectedBoundary>(Ub[patchi]) && bm[patchi].size())
            {
                contrastStart[patchi] = faces.size();
                faces.append(bm[patchi].Cf());
            }
        }
        contrastU = contrast_->exteriorVelocity(*capsules_, faces);
    }

    forAll(bm, patchi)
    {
        const fvPatch& p = bm[patchi];
        if (!p.coupled() && p.size() && !Ub[patchi].fixesValue())
        {
            closed = false;
        }

        vectorField* u = new vectorField(p.size(), Zero);
        wallCorrection_.set(patchi, u);

        if (!isA<ggemCorrectedBoundary>(Ub[patchi]) || !p.size())
        {
            continue;
        }
        vectorField& uRef = *u;
        if (contrastStart[patchi] >= 0)
        {
            uRef += SubList<vector>(contrastU, p.size(), contrastStart[patchi]);
        }

        if
        (
            sources_.empty()
         || !reach.overlaps(boundBox(p.Cf(), false))
        )
        {
            addFlux(p, uRef, flux, area);
            continue;
        }

        // u_l at the faces: each face the sum over the sources within the
        // cut-off (the vector loop of the local sum, in the spreading's
        // refined bins)
        uRef += localVelocityAt
        (
            G, *refinedSourceBins_, sourceForces_, p.Cf()
        );
        if (!faceBins_.set(patchi))
        {
            faceBins_.set(patchi, new pointBins(p.Cf(), G.cutoff()));
        }

        // Faces within a few 1/xi of a membrane (every capsule: the faces
        // are this rank's)
        correctNearSurfaces
        (
            p.Cf(),
            faceBins_[patchi],
            labelList(),
            identity(capsules_ ? capsules_->size() : 0),
            uRef
        );

        addFlux(p, uRef, flux, area);
    }

    reduce(closed, andOp<bool>());

    // In a closed domain the net flux of u_l through the boundary vanishes;
    // its discretisation error (second order) would make the global problem
    // unsolvable: remove it where the correction acts
    if (closed)
    {
        reduce(flux, sumOp<scalar>());
        reduce(area, sumOp<scalar>());
        if (area > VSMALL)
        {
            const scalar q = flux/area;
            forAll(bm, patchi)
            {
                vectorField& u = wallCorrection_[patchi];
                const vectorField nf(bm[patchi].nf());
                forAll(u, facei)
                {
                    if (magSqr(u[facei]) > 0)
                    {
                        u[facei] -= q*nf[facei];
                    }
                }
            }
        }
    }

    wallCorrectionValid_ = true;
    timings_.wall += stepTimings::lap(clock);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::vectorField& Foam::ggemCoupling::wallCorrection
(
    const fvPatch& p
) const
{
    if (!wallCorrectionValid_)
    {
        computeWallCorrections();
    }
    return wallCorrection_[p.index()];
}


// ************************************************************************* //
