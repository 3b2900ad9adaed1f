#pragma once
// SymTensor3<Real>: a symmetric 3x3 tensor stored as its 6 independent entries
// (xx, xy, xz, yy, yz, zz). The correction matrices Binv, B (10) and Bhat (11) are
// symmetric because grad W_ij is parallel to r_ij (NUMERICS.md, Notation), so 6 numbers
// per particle are stored instead of 9.
#include "parallel/Macros.hpp"
#include "parallel/Vec3.hpp"

#include <cmath>

namespace gcsph::sph {

template <class Real>
struct SymTensor3 {
  Real xx{}, xy{}, xz{}, yy{}, yz{}, zz{};

  GCSPH_HD static constexpr SymTensor3 identity() { return SymTensor3{Real(1), Real(0), Real(0), Real(1), Real(0), Real(1)}; }
  GCSPH_HD static constexpr SymTensor3 zero() { return SymTensor3{}; }

  // Entry (a, b), a, b in {0, 1, 2}. Meant for compile-time indices (unrolled loops).
  GCSPH_HD constexpr Real operator()(int a, int b) const
  {
    if (a > b) {
      const int t = a;
      a = b;
      b = t;
    }
    if (a == 0) return b == 0 ? xx : (b == 1 ? xy : xz);
    if (a == 1) return b == 1 ? yy : yz;
    return zz;
  }

  GCSPH_HD constexpr Real trace() const { return xx + yy + zz; }
  GCSPH_HD constexpr Real determinant() const
  {
    return xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
  }
  // Largest |entry|: the scale against which round-off is judged.
  GCSPH_HD Real maxAbs() const
  {
    return fmaxReal(fmaxReal(fmaxReal(std::fabs(xx), std::fabs(xy)), fmaxReal(std::fabs(xz), std::fabs(yy))),
                    fmaxReal(std::fabs(yz), std::fabs(zz)));
  }

  GCSPH_HD constexpr SymTensor3& operator+=(const SymTensor3& o)
  {
    xx += o.xx;
    xy += o.xy;
    xz += o.xz;
    yy += o.yy;
    yz += o.yz;
    zz += o.zz;
    return *this;
  }
  GCSPH_HD constexpr SymTensor3& operator*=(Real s)
  {
    xx *= s;
    xy *= s;
    xz *= s;
    yy *= s;
    yz *= s;
    zz *= s;
    return *this;
  }
  // this += s * (v (x) v)
  GCSPH_HD constexpr void addOuter(Real s, const Vec3<Real>& v)
  {
    xx += s * v.x * v.x;
    xy += s * v.x * v.y;
    xz += s * v.x * v.z;
    yy += s * v.y * v.y;
    yz += s * v.y * v.z;
    zz += s * v.z * v.z;
  }
  // v^T A v
  GCSPH_HD constexpr Real quadraticForm(const Vec3<Real>& v) const
  {
    return xx * v.x * v.x + yy * v.y * v.y + zz * v.z * v.z + Real(2) * (xy * v.x * v.y + xz * v.x * v.z + yz * v.y * v.z);
  }
  // A : M = sum_ab A_ab M_ab with M symmetric too (off-diagonals count twice).
  GCSPH_HD constexpr Real doubleDot(const SymTensor3& m) const
  {
    return xx * m.xx + yy * m.yy + zz * m.zz + Real(2) * (xy * m.xy + xz * m.xz + yz * m.yz);
  }

  // Inverse through the adjugate; the caller has checked that the tensor is well
  // conditioned (GradientCorrection.hpp).
  GCSPH_HD constexpr SymTensor3 inverse() const
  {
    const Real cxx = yy * zz - yz * yz;
    const Real cxy = xz * yz - xy * zz;
    const Real cxz = xy * yz - xz * yy;
    const Real cyy = xx * zz - xz * xz;
    const Real cyz = xy * xz - xx * yz;
    const Real czz = xx * yy - xy * xy;
    const Real invDet = Real(1) / (xx * cxx + xy * cxy + xz * cxz);
    return SymTensor3{cxx * invDet, cxy * invDet, cxz * invDet, cyy * invDet, cyz * invDet, czz * invDet};
  }

  // Smallest eigenvalue by the closed-form trigonometric solution of the characteristic
  // cubic (Smith 1961). Its absolute error is a few ulps of trace(), which is all the
  // conditioning test needs.
  GCSPH_HD Real smallestEigenvalue() const
  {
    const Real q = trace() / Real(3);
    const Real p1 = xy * xy + xz * xz + yz * yz;
    const Real dx = xx - q, dy = yy - q, dz = zz - q;
    const Real p2 = dx * dx + dy * dy + dz * dz + Real(2) * p1;
    if (!(p2 > Real(0))) return q;  // a multiple of the identity (or NaN: propagates via q)
    const Real p = std::sqrt(p2 / Real(6));
    const Real invP = Real(1) / p;
    const SymTensor3 shifted{dx * invP, xy * invP, xz * invP, dy * invP, yz * invP, dz * invP};
    Real r = shifted.determinant() / Real(2);
    r = r < Real(-1) ? Real(-1) : (r > Real(1) ? Real(1) : r);
    const Real phi = std::acos(r) / Real(3);
    const Real twoPiOver3 = Real(2.0943951023931954923);
    return q + Real(2) * p * std::cos(phi + twoPiOver3);
  }

private:
  GCSPH_HD static constexpr Real fmaxReal(Real a, Real b) { return a > b ? a : b; }
};

template <class Real>
GCSPH_HD constexpr Vec3<Real> operator*(const SymTensor3<Real>& a, const Vec3<Real>& v)
{
  return Vec3<Real>{a.xx * v.x + a.xy * v.y + a.xz * v.z, a.xy * v.x + a.yy * v.y + a.yz * v.z,
                    a.xz * v.x + a.yz * v.y + a.zz * v.z};
}

template <class Real>
GCSPH_HD constexpr SymTensor3<Real> operator*(Real s, SymTensor3<Real> a)
{
  return a *= s;
}

}  // namespace gcsph::sph
