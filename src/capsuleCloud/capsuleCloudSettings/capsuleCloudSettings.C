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

#include "capsuleCloudSettings.H"
#include "referenceShape.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::autoPtr<Foam::capsuleMembrane> Foam::capsuleCloudSettings::newMembrane
(
    const word& name,
    const dictionary& capsuleDict
) const
{
    dictionary d(capsuleDict);

    const scalar a =
        referenceShape::New(d.subDict("referenceShape"))->radius();

    // Moduli given directly or as Ca = eta U/Es, CB = EB/(a^2 Es)
    const bool hasCa = d.found("Ca");
    if (hasCa == d.found("Es"))
    {
        FatalIOErrorInFunction(capsuleDict)
            << "capsule " << name << ": give exactly one of Es (surface "
            << "shear modulus) and Ca (capillary number eta U/Es)"
            << exit(FatalIOError);
    }
    if (hasCa)
    {
        const scalar Ca = d.get<scalar>("Ca");
        if (Ca <= 0)
        {
            FatalIOErrorInFunction(capsuleDict)
                << "capsule " << name << ": Ca must be positive, got " << Ca
                << exit(FatalIOError);
        }
        if (!dict_.found("velocityScale"))
        {
            FatalIOErrorInFunction(dict_)
                << "capsule " << name << " gives Ca: velocityScale (the U "
                << "of Ca = eta U/Es: gammaDot a in shear, Ubar in a channel)"
                << " is required" << exit(FatalIOError);
        }
        const scalar U = dict_.get<scalar>("velocityScale");
        d.set("Es", eta_*U/Ca);
    }

    if (d.found("CB"))
    {
        if (d.found("bendingModulus"))
        {
            FatalIOErrorInFunction(capsuleDict)
                << "capsule " << name << ": give at most one of "
                << "bendingModulus and CB (= bendingModulus/(a^2 Es))"
                << exit(FatalIOError);
        }
        const scalar CB = d.get<scalar>("CB");
        if (CB < 0)
        {
            FatalIOErrorInFunction(capsuleDict)
                << "capsule " << name << ": CB must be >= 0, got " << CB
                << exit(FatalIOError);
        }
        d.set("bendingModulus", CB*a*a*d.get<scalar>("Es"));
    }

    return autoPtr<capsuleMembrane>
    (
        new capsuleMembrane(d, d.get<point>("centre"))
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::capsuleCloudSettings::capsuleCloudSettings
(
    const dictionary& dict,
    const scalar eta
)
:
    dict_(dict),
    eta_(eta),
    alpha_(0),
    xi_(0),
    cutoffAlpha_(4),
    nearSurfaceCorrection_(true),
    distributeCapsules_(true),
    outlets_(),
    volumeCorrection_(capsule::volumeCorrectionType::flux),
    maxDilation_(5),
    freeSpace_(false),
    backgroundGradient_(Zero),
    flowDirection_(1, 0, 0),
    gradientDirection_(0, 1, 0),
    writeTotalVelocity_(false),
    SI_(),
    fixedPoints_(),
    fixedForces_()
{
    // GGEM parameters
    const dictionary& ggem = dict_.subDict("ggem");
    alpha_ = ggem.get<scalar>("alpha");
    xi_ = ggem.getOrDefault<scalar>("xi", 3*alpha_);
    cutoffAlpha_ = ggem.getOrDefault<scalar>("cutoff", cutoffAlpha_);
    nearSurfaceCorrection_ =
        ggem.getOrDefault<bool>("nearSurfaceCorrection", nearSurfaceCorrection_);
    if (alpha_ <= 0 || xi_ <= alpha_ || cutoffAlpha_ < 2)
    {
        FatalIOErrorInFunction(ggem)
            << "ggem: need alpha > 0, xi > alpha and cutoff >= 2 (in units "
            << "of 1/alpha); got alpha " << alpha_ << ", xi " << xi_
            << ", cutoff " << cutoffAlpha_ << exit(FatalIOError);
    }

    const word correction
    (
        dict_.getOrDefault<word>
        (
            "volumeCorrection",
            capsule::volumeCorrectionNames[volumeCorrection_]
        )
    );
    if (!capsule::volumeCorrectionNames.found(correction))
    {
        FatalIOErrorInFunction(dict_)
            << "volumeCorrection " << correction << " unknown; valid: "
            << capsule::volumeCorrectionNames.sortedToc()
            << exit(FatalIOError);
    }
    volumeCorrection_ = capsule::volumeCorrectionNames[correction];

    maxDilation_ = dict_.getOrDefault<scalar>("maxDilation", maxDilation_);
    distributeCapsules_ =
        dict_.getOrDefault<bool>("distributeCapsules", distributeCapsules_);
    outlets_ = dict_.getOrDefault<wordList>("outlets", wordList());
    if (maxDilation_ <= 1)
    {
        FatalIOErrorInFunction(dict_)
            << "maxDilation must be > 1, got " << maxDilation_
            << exit(FatalIOError);
    }

    freeSpace_ = dict_.isDict("freeSpace");
    if (freeSpace_)
    {
        const dictionary& fs = dict_.subDict("freeSpace");
        backgroundGradient_ = fs.get<tensor>("backgroundGradient");
        const scalar trace = tr(backgroundGradient_);
        if (mag(trace) > 1e-12*(mag(backgroundGradient_) + VSMALL))
        {
            FatalIOErrorInFunction(fs)
                << "backgroundGradient must be traceless (incompressible), "
                << "got trace " << trace << exit(FatalIOError);
        }
    }

    const dictionary plane(dict_.subOrEmptyDict("shearPlane"));
    flowDirection_ =
        plane.getOrDefault<vector>("flowDirection", flowDirection_);
    gradientDirection_ =
        plane.getOrDefault<vector>("gradientDirection", gradientDirection_);

    writeTotalVelocity_ =
        dict_.getOrDefault<bool>("writeTotalVelocity", writeTotalVelocity_);

    // Fixed point forces
    DynamicList<point> fp;
    DynamicList<vector> ff;
    for (const entry& e : dict_.subOrEmptyDict("pointForces"))
    {
        if (e.isDict())
        {
            fp.append(e.dict().get<point>("position"));
            ff.append(e.dict().get<vector>("force"));
        }
    }
    fixedPoints_.transfer(fp);
    fixedForces_.transfer(ff);

    const dictionary caps(dict_.subOrEmptyDict("capsules"));
    bool anyCapsule = false;
    for (const entry& e : caps)
    {
        anyCapsule = anyCapsule || e.isDict();
    }
    if (!anyCapsule && fixedPoints_.empty())
    {
        FatalIOErrorInFunction(dict_)
            << "no capsule dictionaries in 'capsules' and no 'pointForces'"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::capsuleCloudSettings::openPatch
(
    const fvBoundaryMesh& bm,
    const word& name,
    const dictionary& dict,
    const word& keyword
)
{
    const label patchi = bm.findPatchID(name);
    if (patchi < 0 || bm[patchi].coupled())
    {
        wordList valid;
        for (const fvPatch& p : bm)
        {
            if (!p.coupled())
            {
                valid.append(p.name());
            }
        }
        FatalIOErrorInFunction(dict)
            << keyword << ": " << name << " is not a non-coupled patch of "
            << "the mesh; valid: " << valid << exit(FatalIOError);
    }
    return patchi;
}


Foam::autoPtr<Foam::capsule> Foam::capsuleCloudSettings::newCapsule
(
    const word& name,
    const dictionary& capsuleDict
) const
{
    autoPtr<capsule> c(new capsule(name, newMembrane(name, capsuleDict)));
    if (capsuleDict.found("force"))
    {
        c->setExternalForce(Function1<vector>::New("force", capsuleDict));
    }

    const scalar lambda =
        capsuleDict.getOrDefault<scalar>("viscosityRatio", 1);
    if (!(lambda > 0) || !std::isfinite(lambda))
    {
        FatalIOErrorInFunction(capsuleDict)
            << "capsule " << name << ": viscosityRatio (inside / outside "
            << "viscosity) must be positive and finite, got " << lambda
            << exit(FatalIOError);
    }
    c->setViscosityRatio(lambda);
    return c;
}


Foam::PtrList<Foam::capsule> Foam::capsuleCloudSettings::newCapsules() const
{
    PtrList<capsule> capsules;
    for (const entry& e : dict_.subOrEmptyDict("capsules"))
    {
        if (e.isDict())
        {
            capsules.append(newCapsule(e.keyword(), e.dict()).ptr());
        }
    }
    return capsules;
}


Foam::capsuleCloudSettings::unitsSI Foam::capsuleCloudSettings::SI
(
    const PtrList<capsule>& capsules
) const
{
    // The stress scale is Es/length, the time scale eta length/Es (both
    // with the first capsule's Es in the case's units and in SI)
    unitsSI u;
    if (!dict_.isDict("SI") || capsules.empty())
    {
        return u;
    }
    const dictionary& si = dict_.subDict("SI");
    const scalar etaSI = si.get<scalar>("viscosity");
    u.length = si.get<scalar>("length");
    const scalar EsSI = si.get<scalar>("Es");
    if (etaSI <= 0 || u.length <= 0 || EsSI <= 0)
    {
        FatalIOErrorInFunction(si)
            << "SI: viscosity, length and Es must be positive"
            << exit(FatalIOError);
    }
    const scalar Es = capsules[0].membrane().law().Es();
    u.active = true;
    u.tension = EsSI/Es;
    u.stress = u.tension/u.length;
    u.time = (etaSI*u.length/EsSI)/(eta_/Es);
    return u;
}


// ************************************************************************* //
