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
    The restart state in <time>/uniform/capsules, and U + u_l at write
    times.  The time series and the membranes for ParaView are written by
    function objects (capsuleTimeSeries, capsuleVTK).

\*---------------------------------------------------------------------------*/

#include "capsuleCloud.H"
#include "Time.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::capsuleCloud::readState()
{
    const fileName stateFile(mesh_.time().timePath()/"uniform"/"capsules");
    if (!isFile(stateFile))
    {
        // A run starting later than t = 0 continues an earlier one: without
        // the state it would silently restart the capsules from their
        // initial shapes
        if (mesh_.time().value() > 0 && moving())
        {
            FatalErrorInFunction
                << "no capsule state " << stateFile << " at the start time "
                << mesh_.time().timeName() << " (a run killed while writing "
                << "this time?): start from an earlier write time (startFrom "
                << "startTime; startTime <time>;), or from t = 0"
                << exit(FatalError);
        }
        return false;
    }

    IFstream is(stateFile);
    if (!is.good())
    {
        FatalErrorInFunction
            << "cannot read the capsule state " << stateFile
            << exit(FatalError);
    }

    // The header sets the stream's format (ascii or binary, as writeFormat
    // wrote it); then the entries
    IOobject header(*this);
    if (!header.readHeader(is))
    {
        FatalErrorInFunction
            << "the capsule state " << stateFile << " has no FoamFile header"
            << exit(FatalError);
    }
    const dictionary state(is);

    stepIndex_ = state.getOrDefault<label>("timeIndex", 0);

    // The capsules released at the inlet before this time
    if (release_.valid())
    {
        const label n = state.getOrDefault<label>("released", 0);
        release_->setReleased(n);
        const label before = capsules_.size();
        for (label k = 0; k < n; ++k)
        {
            const word name(capsuleRelease::capsuleName(k));
            if (state.isDict(name))
            {
                capsules_.append(release_->newCapsule(name, Zero).ptr());
            }
        }
        capsulesAppended(before);
    }

    // The capsules that had left before this time
    const wordList gone(state.getOrDefault<wordList>("removed", wordList()));
    if (gone.size())
    {
        boolList keep(capsules_.size(), true);
        forAll(capsules_, ci)
        {
            if (gone.found(capsules_[ci].name()))
            {
                removed_.append(capsules_[ci].name());
                keep[ci] = false;
            }
        }
        keepCapsules(keep);
    }

    for (capsule& c : capsules_)
    {
        if (!state.isDict(c.name()))
        {
            FatalIOErrorInFunction(state)
                << "capsule " << c.name() << " of constant/capsuleProperties "
                << "has no state in " << stateFile
                << exit(FatalIOError);
        }
        c.readState(state.subDict(c.name()));
    }

    // The ranks that did the last local sum, if this run has as many
    if (coupling_.distributed() && state.found("owners"))
    {
        const labelList owners(state.get<labelList>("owners"));
        if
        (
            state.get<label>("ranks") == Pstream::nProcs()
         && owners.size() == capsules_.size()
        )
        {
            coupling_.setOwners(owners);
        }
    }

    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::capsuleCloud::writeData(Ostream& os) const
{
    os.writeEntry("timeIndex", stepIndex_);
    if (removed_.size())
    {
        os.writeEntry("removed", wordList(removed_));
    }
    if (release_.valid())
    {
        os.writeEntry("released", release_->released());
    }
    // The ranks that did the capsules' last local sum (a restart on as
    // many ranks sums in the same order)
    const labelList& owners = coupling_.lastSumOwners();
    if (coupling_.distributed() && owners.size() == capsules_.size())
    {
        os.writeEntry("ranks", Pstream::nProcs());
        os.writeEntry("owners", owners);
    }
    for (const capsule& c : capsules_)
    {
        c.writeState(os);
    }
    return os.good();
}


bool Foam::capsuleCloud::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType,
    const bool valid
) const
{
    clockValue clock(true);
    const Time& runTime = mesh_.time();

    // State: in the case's format at full precision, written to a temporary
    // file and renamed, so that a run killed while writing leaves the last
    // state intact (not compressed: the rename needs the file's own name)
    const fileName dir(runTime.timePath()/"uniform");
    mkDir(dir);
    const fileName file(dir/"capsules");
    {
        OFstream os(file + ".tmp", fmt, ver);
        os.precision(17);
        IOobject header(*this);
        header.instance() = runTime.timeName();
        header.writeHeader(os, type());
        writeData(os);
        os << nl;
        if (!os.good())
        {
            FatalErrorInFunction
                << "cannot write the capsule state " << file
                << exit(FatalError);
        }
    }
    if (!mv(file + ".tmp", file))
    {
        FatalErrorInFunction
            << "cannot rename " << file << ".tmp to " << file
            << exit(FatalError);
    }

    // The total velocity U + u_l at the cell centres
    if (settings_.writeTotalVelocity())
    {
        coupling_.totalVelocity()().write();
    }

    timings_.output += clock.elapsed();

    return valid;
}


// ************************************************************************* //
