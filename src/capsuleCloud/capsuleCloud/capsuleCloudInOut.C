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
    Capsules entering at an inlet (capsuleRelease) and leaving through an
    outlet patch.  Leaving: removed from the
    cloud after the move that takes a membrane point out of the mesh, where
    every point outside is nearer a face of an outlet than any other
    boundary face (elsewhere points outside the mesh stay an instability:
    a capsule crossing a wall).  Identical on every rank: the decision
    uses the points of all ranks and all ranks hold all capsules.

\*---------------------------------------------------------------------------*/

#include "capsuleCloud.H"
#include "membraneVTKWriter.H"
#include "Time.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::capsuleCloud::capsulesChanged(const labelUList& previous)
{
    gapCapsule_.setSize(capsules_.size(), GREAT);
    gapWall_.setSize(capsules_.size(), GREAT);
    localVelocity_.clear();
    coupling_.capsulesChanged(previous);
}


void Foam::capsuleCloud::keepCapsules(const boolUList& keep)
{
    PtrList<capsule> kept(capsules_.size());
    labelList previous(capsules_.size());
    label k = 0;
    forAll(capsules_, ci)
    {
        if (keep[ci])
        {
            previous[k] = ci;
            kept.set(k++, capsules_.release(ci));
        }
    }
    kept.setSize(k);
    previous.setSize(k);
    capsules_.transfer(kept);
    capsulesChanged(previous);
}


void Foam::capsuleCloud::capsulesAppended(const label before)
{
    labelList previous(capsules_.size(), -1);
    SubList<label>(previous, before) = identity(before);
    capsulesChanged(previous);
}


Foam::label Foam::capsuleCloud::index(const capsule& c) const
{
    forAll(capsules_, i)
    {
        if (&capsules_[i] == &c)
        {
            return i;
        }
    }
    return -1;
}


Foam::label Foam::capsuleCloud::removeLeaving()
{
    if (outletPatches_.empty() || freeSpace() || capsules_.empty())
    {
        return 0;
    }

    const fvBoundaryMesh& bm = mesh_.boundary();
    boolList leaving(capsules_.size(), false);

    // All points in one search, then each capsule's points outside
    labelList offset;
    const pointField all(ggemCoupling::allPoints(capsules_, offset));
    const labelList allOut(coupling_.pointsOutside(all));
    if (allOut.empty())
    {
        return 0;
    }
    label next = 0;
    forAll(capsules_, ci)
    {
        DynamicList<label> outList;
        while (next < allOut.size() && allOut[next] < offset[ci + 1])
        {
            outList.append(allOut[next++] - offset[ci]);
        }
        const labelList out(std::move(outList));
        if (out.empty())
        {
            continue;
        }
        const SubList<point> x(all, offset[ci + 1] - offset[ci], offset[ci]);

        // Each point's distance to the nearest outlet face and to the
        // nearest other boundary face (all ranks)
        const pointField xw(coupling_.wrapped(pointField(x, out)));
        scalarList dOutlet(out.size(), GREAT), dOther(out.size(), GREAT);
        forAll(bm, patchi)
        {
            const fvPatch& p = bm[patchi];
            if (p.coupled() || !p.size())
            {
                continue;
            }
            const bool outlet = outletPatches_.found(patchi);
            const vectorField& Cf = p.Cf();
            forAll(xw, k)
            {
                scalar d2 = GREAT;
                forAll(Cf, facei)
                {
                    d2 = min(d2, magSqr(xw[k] - Cf[facei]));
                }
                scalar& d = (outlet ? dOutlet[k] : dOther[k]);
                d = min(d, std::sqrt(d2));
            }
        }
        Pstream::listCombineGather(dOutlet, minEqOp<scalar>());
        Pstream::listCombineScatter(dOutlet);
        Pstream::listCombineGather(dOther, minEqOp<scalar>());
        Pstream::listCombineScatter(dOther);

        bool throughOutlet = true;
        forAll(out, k)
        {
            throughOutlet = throughOutlet && dOutlet[k] < dOther[k];
        }
        leaving[ci] = throughOutlet;
    }

    if (!leaving.found(true))
    {
        return 0;
    }

    label nRemoved = 0;
    boolList keep(capsules_.size(), true);
    forAll(capsules_, ci)
    {
        if (!leaving[ci])
        {
            continue;
        }
        keep[ci] = false;
        const capsule& c = capsules_[ci];
        Info<< "Capsules: " << c.name() << " left through an outlet at time "
            << mesh_.time().timeName() << " (centre "
            << c.unwrappedCentre() << "): removed, "
            << capsules_.size() - 1 - nRemoved << " left" << endl;
        if (Pstream::master())
        {
            const fileName dir(mesh_.time().globalPath()/"VTK"/"removed");
            mkDir(dir);
            membraneVTKWriter::write
            (
                c.membrane(),
                dir/(c.name() + "_" + mesh_.time().timeName() + ".vtp"),
                mesh_.time().value()
            );
        }
        removed_.append(c.name());
        ++nRemoved;
    }
    keepCapsules(keep);
    return nRemoved;
}


Foam::label Foam::capsuleCloud::releaseEntering()
{
    if (!release_.valid())
    {
        return 0;
    }
    const label before = capsules_.size();
    const label added =
        release_->release(mesh_.time().value(), capsules_, imageShifts());
    if (added)
    {
        capsulesAppended(before);
    }
    return added;
}


// ************************************************************************* //
