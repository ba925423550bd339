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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline Foam::label Foam::pointBins::coord
(
    const scalar x,
    const scalar o,
    const label n
) const
{
    const label c = label(std::floor((x - o)/h_));
    return c < 0 ? 0 : (c >= n ? n - 1 : c);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Op>
void Foam::pointBins::forNeighbours
(
    const point& x,
    const scalar radius,
    Op op
) const
{
    if (points_.empty())
    {
        return;
    }

    const scalar r2max = radius*radius;

    // Bins overlapping the box [x - radius, x + radius]
    const label i0 = coord(x.x() - radius, origin_.x(), nx_);
    const label i1 = coord(x.x() + radius, origin_.x(), nx_);
    const label j0 = coord(x.y() - radius, origin_.y(), ny_);
    const label j1 = coord(x.y() + radius, origin_.y(), ny_);
    const label k0 = coord(x.z() - radius, origin_.z(), nz_);
    const label k1 = coord(x.z() + radius, origin_.z(), nz_);

    // Skip queries whose box misses the grid entirely
    if
    (
        x.x() + radius < origin_.x() || x.x() - radius > origin_.x() + nx_*h_
     || x.y() + radius < origin_.y() || x.y() - radius > origin_.y() + ny_*h_
     || x.z() + radius < origin_.z() || x.z() - radius > origin_.z() + nz_*h_
    )
    {
        return;
    }

    for (label k = k0; k <= k1; ++k)
    {
        for (label j = j0; j <= j1; ++j)
        {
            const label row = (k*ny_ + j)*nx_;
            const label first = start_[row + i0];
            const label last = start_[row + i1 + 1];
            for (label s = first; s < last; ++s)
            {
                const vector r = x - points_[s];
                const scalar r2 = magSqr(r);
                if (r2 < r2max)
                {
                    op(index_[s], r, r2);
                }
            }
        }
    }
}


// ************************************************************************* //
