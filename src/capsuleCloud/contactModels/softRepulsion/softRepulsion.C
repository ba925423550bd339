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

#include "softRepulsion.H"
#include "pointBins.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{
    defineTypeNameAndDebug(softRepulsion, 0);
    addToRunTimeSelectionTable(contactModel, softRepulsion, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactModels::softRepulsion::softRepulsion(const dictionary& dict)
:
    contactModel(dict),
    range_(dict.get<scalar>("range")),
    pressure_(dict.get<scalar>("pressure"))
{
    if (range_ <= 0 || pressure_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "contact (softRepulsion): range and pressure must be "
            << "positive, got range " << range_ << ", pressure " << pressure_
            << exit(FatalIOError);
    }
}


Foam::contactModels::softRepulsion::softRepulsion
(
    const scalar range,
    const scalar pressure
)
:
    contactModel(dictionary()),
    range_(range),
    pressure_(pressure)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::contactModels::softRepulsion::pressure(const scalar h) const
{
    if (h >= range_)
    {
        return 0;
    }
    const scalar s = 1 - max(h, scalar(0))/range_;
    return pressure_*s*s;
}


Foam::scalar Foam::contactModels::softRepulsion::pairKernel
(
    const scalar r
) const
{
    if (r >= range_)
    {
        return 0;
    }
    const scalar rr = max(r, 0.05*range_);
    const scalar s = 1 - rr/range_;
    return
        pressure_/(2*constant::mathematical::pi)
       *(s*s/(rr*rr) + 2*s/(range_*rr));
}


void Foam::contactModels::softRepulsion::addMembraneForces
(
    const UList<pointField>& x,
    const UList<scalarField>& w,
    UList<vectorField>& F,
    scalarList& gap,
    const boolUList& targets
) const
{
    gap = GREAT;

    // All points in one cell list, with their membrane
    label n = 0;
    for (const pointField& xi : x)
    {
        n += xi.size();
    }
    pointField all(n);
    labelList owner(n), local(n);
    n = 0;
    forAll(x, a)
    {
        forAll(x[a], p)
        {
            all[n] = x[a][p];
            owner[n] = a;
            local[n] = p;
            ++n;
        }
    }
    if (x.size() < 2)
    {
        return;
    }

    const scalar search = 2*range_;
    const pointBins bins(all, search);

    forAll(x, a)
    {
        if (targets.size() && !targets[a])
        {
            continue;
        }
        forAll(x[a], p)
        {
            vector f(Zero);
            bins.forNeighbours
            (
                x[a][p],
                search,
                [&](const label j, const vector& r, const scalar r2)
                {
                    const label b = owner[j];
                    if (b == a)
                    {
                        return;
                    }
                    const scalar d = std::sqrt(r2);
                    gap[a] = min(gap[a], d);
                    if (d < range_ && d > VSMALL)
                    {
                        // r = x_i - x_j: pushes i away from j
                        f += (w[b][local[j]]*pairKernel(d)/d)*r;
                    }
                }
            );
            F[a][p] += w[a][p]*f;
        }
    }
}


void Foam::contactModels::softRepulsion::addWallForces
(
    const UList<pointField>& x,
    const UList<scalarField>& w,
    const wallFaces& walls,
    UList<vectorField>& F,
    scalarList& gap
) const
{
    gap = GREAT;
    if (walls.centres.empty())
    {
        return;
    }

    // A face's centre is within its size of any point of its plane that
    // it covers: search that far beyond the range
    const scalar faceSize = std::sqrt(max(walls.areas));
    const scalar search = 2*range_ + faceSize;
    const pointBins bins(walls.centres, search);

    forAll(x, a)
    {
        forAll(x[a], p)
        {
            // The nearest face centre
            label nearest = -1;
            scalar best = GREAT;
            bins.forNeighbours
            (
                x[a][p],
                search,
                [&](const label facei, const vector&, const scalar r2)
                {
                    if (r2 < best)
                    {
                        best = r2;
                        nearest = facei;
                    }
                }
            );
            if (nearest < 0)
            {
                continue;
            }
            const vector& n = walls.normals[nearest];
            const scalar d = (x[a][p] - walls.centres[nearest]) & n;
            if (d < 2*range_)
            {
                gap[a] = min(gap[a], d);
            }
            if (d < range_)
            {
                F[a][p] += (w[a][p]*pressure(d))*n;
            }
        }
    }
}


// ************************************************************************* //
