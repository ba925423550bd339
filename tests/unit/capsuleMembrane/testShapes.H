/*---------------------------------------------------------------------------*\
  ggemCapsuleFoam unit tests: shapes with closed forms for the membrane tests
\*---------------------------------------------------------------------------*/

#ifndef testShapes_H
#define testShapes_H

#include "referenceShape.H"
#include "associatedLegendreTable.H"
#include "tensor.H"

#include <cmath>

namespace Foam
{
namespace testShapes
{

//- r = R (1 + eps Y), Y = P_l^m(cos t) cos(m p) (orthonormal P of eq. 6)
class perturbedSphere : public referenceShape
{
public:
    scalar R, eps;
    int l, m;

    perturbedSphere(scalar R, scalar eps, int l, int m)
    : R(R), eps(eps), l(l), m(m)
    {}

    autoPtr<referenceShape> clone() const
    {
        return autoPtr<referenceShape>(new perturbedSphere(*this));
    }

    scalar Y(scalar t, scalar p) const
    {
        return associatedLegendreTable::value(l, m, std::cos(t))*std::cos(m*p);
    }

    vector position(const scalar t, const scalar p) const
    {
        const scalar r = R*(1 + eps*Y(t, p));
        return r*vector(std::sin(t)*std::cos(p), std::sin(t)*std::sin(p), std::cos(t));
    }

    scalar radius() const { return R; }
    void write(Ostream&) const {}
    const word& type() const { static word w("perturbedSphere"); return w; }
};


//- Any shape mapped by a linear transformation x -> A x
class transformedShape : public referenceShape
{
public:
    const referenceShape& base;
    tensor A;

    transformedShape(const referenceShape& base, const tensor& A)
    : base(base), A(A)
    {}

    autoPtr<referenceShape> clone() const
    {
        return autoPtr<referenceShape>(new transformedShape(*this));
    }

    vector position(const scalar t, const scalar p) const
    {
        return A & base.position(t, p);
    }

    scalar radius() const { return base.radius(); }
    void write(Ostream&) const {}
    const word& type() const { static word w("transformedShape"); return w; }
};

} // End namespace testShapes
} // End namespace Foam

#endif
