/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: the plane Poiseuille inlet profile
\*---------------------------------------------------------------------------*/

#include "catch2/catch.hpp"
#include "planePoiseuille.H"

using Foam::PatchFunction1Types::planePoiseuille;

TEST_CASE("face averages of the Poiseuille profile give the exact flow rate",
          "[boundaryConditions]")
{
    // The mean of 6 xi (1 - xi) over [0, 1] is 1: the sum over n equal faces
    // of (face average)*(1/n) must be 1 for any n, unlike the face centres
    for (const int n : {1, 2, 3, 6, 12, 25})
    {
        double flowRate = 0;
        double midpoint = 0;
        for (int i = 0; i < n; ++i)
        {
            flowRate += planePoiseuille::faceAverage(double(i)/n, double(i + 1)/n)/n;
            const double xi = (i + 0.5)/n;
            midpoint += 6*xi*(1 - xi)/n;
        }
        CHECK(flowRate == Approx(1).epsilon(1e-14));
        // the face-centre rule is off by 1/(2 n^2)
        CHECK(midpoint - 1 == Approx(0.5/(n*n)).epsilon(1e-12));
    }
}


TEST_CASE("the Poiseuille profile is symmetric and vanishes at the walls",
          "[boundaryConditions]")
{
    CHECK(planePoiseuille::faceAverage(0, 0) == 0);
    CHECK(planePoiseuille::faceAverage(1, 1) == 0);
    CHECK(planePoiseuille::faceAverage(0.5, 0.5) == Approx(1.5));
    CHECK(planePoiseuille::faceAverage(0.1, 0.3)
       == Approx(planePoiseuille::faceAverage(0.7, 0.9)));
}


// ************************************************************************* //
