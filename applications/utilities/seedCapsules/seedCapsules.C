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
    seedCapsules

Group
    grpGgemUtilities

Description
    Fills a box of the mesh with non-overlapping capsules at a volume
    fraction, as setFields fills a region with values: random positions
    (random sequential addition of the capsules' bounding spheres, each
    inside the box and inside the mesh) and random orientations of the
    reference shape's axis, reproducible from a seed; each capsule copies a
    template dictionary (law, moduli, shape, resolution).

    Reads system/seedCapsulesDict and writes constant/seededCapsules, the
    capsule entries for constant/capsuleProperties:
    \verbatim
    capsules
    {
        #include "seededCapsules"
    }
    \endverbatim

    Random sequential addition jams (near 0.28 in a walled box, 0.38 in
    bulk); beyond it the missing capsules are placed at random and the
    overlaps relaxed pairwise until none is left (relax yes, the default).
    A fraction it cannot reach either way is a fatal error naming the
    fraction reached.

Usage
    system/seedCapsulesDict:
    \verbatim
    box             (-4 -4 -4) (4 4 4);     // the centres' region (min max)
    volumeFraction  0.1;        // of the box's volume, by reference volume
    seed            1;
    gap             0.1;        // least gap between bounding spheres
    randomOrientation yes;      // the shape's z axis uniformly on the sphere
    maxAttempts     100000;     // of random sequential addition
    relax           yes;        // then place the rest and relax overlaps
    maxSweeps       2000;
    prefix          c;          // capsule names c0, c1, ...
    template
    {
        N               12;
        M               24;
        law             neoHookean;
        Ca              0.3;
        referenceShape  { type sphere; radius 1; }
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "Random.H"
#include "OFstream.H"
#include "referenceShape.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Fill a box of the mesh with non-overlapping capsules at a volume"
        " fraction (writes constant/seededCapsules)"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    IOdictionary dict
    (
        IOobject
        (
            "seedCapsulesDict",
            runTime.system(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    // As boxToCell: box (min) (max);
    List<point> box(2);
    {
        ITstream& is = dict.lookup("box");
        is >> box[0] >> box[1];
    }
    if (cmptMin(box[1] - box[0]) <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "box: give its lower and upper corners, (min) (max) with "
            << "min < max, got " << box << exit(FatalIOError);
    }
    const scalar fraction = dict.get<scalar>("volumeFraction");
    if (fraction <= 0 || fraction >= 0.64)
    {
        FatalIOErrorInFunction(dict)
            << "volumeFraction must be in (0, 0.64), got " << fraction
            << exit(FatalIOError);
    }
    const label seed = dict.getOrDefault<label>("seed", 1);
    const scalar gap = dict.getOrDefault<scalar>("gap", 0);
    const bool randomOrientation =
        dict.getOrDefault<bool>("randomOrientation", true);
    const label maxAttempts = dict.getOrDefault<label>("maxAttempts", 100000);
    const word prefix(dict.getOrDefault<word>("prefix", "c"));
    const dictionary& tmpl = dict.subDict("template");

    // The reference shape's volume and bounding radius (sampled)
    const autoPtr<referenceShape> shape
    (
        referenceShape::New(tmpl.subDict("referenceShape"))
    );
    const scalar inflation = tmpl.getOrDefault<scalar>("inflation", 0);
    scalar R = 0;
    {
        const label n = 64;
        for (label i = 0; i <= n; ++i)
        {
            for (label j = 0; j < 2*n; ++j)
            {
                const scalar theta = constant::mathematical::pi*i/n;
                const scalar phi = constant::mathematical::pi*j/n;
                R = max(R, mag(shape->position(theta, phi)));
            }
        }
        R *= (1 + inflation);
    }

    // Its volume (1/3) int x.n dA by the midpoint rule in (theta, phi)
    scalar V1 = 0;
    {
        const label n = 256;
        const scalar dt = constant::mathematical::pi/n, dp = dt, h = 1e-5;
        for (label i = 0; i < n; ++i)
        {
            const scalar theta = (i + 0.5)*dt;
            for (label j = 0; j < 2*n; ++j)
            {
                const scalar phi = (j + 0.5)*dp;
                const vector x(shape->position(theta, phi));
                const vector xt
                (
                    (shape->position(theta + h, phi) - shape->position(theta - h, phi))/(2*h)
                );
                const vector xp
                (
                    (shape->position(theta, phi + h) - shape->position(theta, phi - h))/(2*h)
                );
                V1 += (x & (xt ^ xp))*dt*dp/3;
            }
        }
        V1 = mag(V1)*pow3(1 + inflation);
    }

    const vector L(box[1] - box[0]);
    const scalar boxVolume = L.x()*L.y()*L.z();
    const label nTarget = label(std::ceil(fraction*boxVolume/V1));
    const vector span(box[1] - box[0] - 2*R*vector::one);
    if (cmptMin(span) < 0)
    {
        FatalIOErrorInFunction(dict)
            << "box " << box << " is narrower than a capsule (bounding "
            << "radius " << R << ")" << exit(FatalIOError);
    }

    Info<< "Seeding " << nTarget << " capsules of volume " << V1
        << " and bounding radius " << R << " in the box " << box
        << " (volume fraction " << fraction << ", seed " << seed << ")"
        << endl;

    Random rng(seed);

    // A uniform direction on the sphere (the shape's axis), or z
    const auto randomAxis = [&rng, randomOrientation]()
    {
        if (!randomOrientation)
        {
            return vector(0, 0, 1);
        }
        const scalar z = 2*rng.sample01<scalar>() - 1;
        const scalar phi = constant::mathematical::twoPi*rng.sample01<scalar>();
        const scalar s = std::sqrt(max(1 - z*z, scalar(0)));
        return vector(s*std::cos(phi), s*std::sin(phi), z);
    };

    DynamicList<point> centres;
    DynamicList<vector> axes;
    const scalar minDistance = 2*R + gap;
    label attempts = 0;
    while (centres.size() < nTarget && attempts < maxAttempts)
    {
        ++attempts;
        const point x
        (
            box[0] + R*vector::one + cmptMultiply(span, rng.sample01<vector>())
        );
        bool free = true;
        for (const point& c : centres)
        {
            if (magSqr(c - x) < sqr(minDistance))
            {
                free = false;
                break;
            }
        }
        if (!free || mesh.findCell(x) < 0)
        {
            continue;
        }
        centres.append(x);
        axes.append(randomAxis());
    }

    // Beyond what random sequential addition reaches (it jams near 0.28
    // in a walled box, 0.38 in bulk): the missing capsules at random
    // positions, then overlaps relaxed by moving each pair apart along its
    // line of centres until none is left (a random loose packing)
    label sweeps = 0;
    if (centres.size() < nTarget && dict.getOrDefault<bool>("relax", true))
    {
        const label nRsa = centres.size();
        while (centres.size() < nTarget)
        {
            centres.append
            (
                box[0] + R*vector::one
              + cmptMultiply(span, rng.sample01<vector>())
            );
            axes.append(randomAxis());
        }
        const label maxSweeps = dict.getOrDefault<label>("maxSweeps", 2000);
        const point lo(box[0] + R*vector::one);
        const point hi(box[1] - R*vector::one);
        // Overlaps below 1e-6 of the distance are round-off of the pushes
        const scalar tolerance = 1e-6*minDistance;
        bool overlap = true;
        scalar worst = 0;
        while (overlap && sweeps < maxSweeps)
        {
            ++sweeps;
            overlap = false;
            worst = 0;
            forAll(centres, i)
            {
                for (label j = i + 1; j < centres.size(); ++j)
                {
                    vector d(centres[j] - centres[i]);
                    const scalar md = mag(d);
                    const scalar o = minDistance - md;
                    if (o > tolerance)
                    {
                        overlap = true;
                        worst = max(worst, o);
                        const vector e
                        (
                            md > VSMALL ? d/md : vector(1, 0, 0)
                        );
                        centres[i] -= 0.51*o*e;
                        centres[j] += 0.51*o*e;
                    }
                }
            }
            for (point& x : centres)
            {
                x = max(lo, min(hi, x));
            }
        }
        bool inside = true;
        for (const point& x : centres)
        {
            inside = inside && mesh.findCell(x) >= 0;
        }
        if (overlap || !inside)
        {
            FatalIOErrorInFunction(dict)
                << "volumeFraction " << fraction << " not reached: random "
                << "sequential addition placed " << nRsa << " of " << nTarget
                << " capsules (volume fraction " << nRsa*V1/boxVolume
                << ") and " << sweeps << " sweeps (maxSweeps) of overlap "
                << "relaxation left " << (overlap ? "overlaps (the largest "
                   + Foam::name(worst) + ")" : "a centre outside the mesh")
                << ". Lower volumeFraction or gap, or "
                << "enlarge the box" << exit(FatalIOError);
        }
        Info<< "Random sequential addition placed " << nRsa << "; "
            << nTarget - nRsa << " more placed at random and the overlaps "
            << "relaxed in " << sweeps << " sweeps" << endl;
    }

    const scalar reached = centres.size()*V1/boxVolume;
    if (centres.size() < nTarget)
    {
        FatalIOErrorInFunction(dict)
            << "volumeFraction " << fraction << " not reached in "
            << maxAttempts << " attempts (maxAttempts): " << centres.size()
            << " of " << nTarget << " capsules placed, volume fraction "
            << reached << ". Lower volumeFraction or gap, or enlarge the box"
            << exit(FatalIOError);
    }

    const fileName out(runTime.constant()/"seededCapsules");
    OFstream os(out);
    os.precision(12);
    os  << "// Written by seedCapsules from system/seedCapsulesDict (seed "
        << seed << "): " << centres.size() << " capsules, volume fraction "
        << reached << nl << "// Include in capsuleProperties: capsules { "
        << "#include \"seededCapsules\" }" << nl << nl;
    forAll(centres, i)
    {
        dictionary c(tmpl);
        c.set("centre", centres[i]);
        if (randomOrientation)
        {
            c.set("orientation", axes[i]);
        }
        os.beginBlock(word(prefix + Foam::name(i)));
        c.write(os, false);
        os.endBlock() << nl;
    }

    Info<< "Wrote " << centres.size() << " capsules (volume fraction "
        << reached << ", " << attempts << " attempts) to " << out << nl
        << "\nEnd\n" << endl;

    return 0;
}


// ************************************************************************* //
