#pragma once
// Mat3<Real>: a general 3x3 matrix, stored by rows, for the corrected velocity gradient
// (grad^c u)_ab = d u_b / d x_a (NUMERICS.md, (12)): 9 numbers per particle.
#include "parallel/Macros.hpp"
#include "parallel/Vec3.hpp"
#include "sph/SymTensor3.hpp"

namespace gcsph::sph {

template <class Real>
struct Mat3 {
  Vec3<Real> r0{}, r1{}, r2{};  // rows: r_a = (d u_x / d x_a, d u_y / d x_a, d u_z / d x_a)

  GCSPH_HD constexpr const Vec3<Real>& row(int a) const { return a == 0 ? r0 : (a == 1 ? r1 : r2); }
  GCSPH_HD constexpr Real operator()(int a, int b) const { return row(a)[b]; }
  // Column b: the gradient of the component u_b.
  GCSPH_HD constexpr Vec3<Real> column(int b) const { return Vec3<Real>{r0[b], r1[b], r2[b]}; }
  GCSPH_HD constexpr Real trace() const { return r0.x + r1.y + r2.z; }
  GCSPH_HD constexpr Mat3 transpose() const { return Mat3{column(0), column(1), column(2)}; }

  // this += a (x) b, i.e. M_cd += a_c b_d
  GCSPH_HD constexpr void addOuter(const Vec3<Real>& a, const Vec3<Real>& b)
  {
    r0 += a.x * b;
    r1 += a.y * b;
    r2 += a.z * b;
  }
};

// S * M for a symmetric S: (S M)_ab = sum_c S_ac M_cb.
template <class Real>
GCSPH_HD constexpr Mat3<Real> operator*(const SymTensor3<Real>& s, const Mat3<Real>& m)
{
  return Mat3<Real>{s.xx * m.r0 + s.xy * m.r1 + s.xz * m.r2, s.xy * m.r0 + s.yy * m.r1 + s.yz * m.r2,
                    s.xz * m.r0 + s.yz * m.r1 + s.zz * m.r2};
}

// M^T v: (M^T v)_b = sum_a M_ab v_a, e.g. the directional derivative of u along v.
template <class Real>
GCSPH_HD constexpr Vec3<Real> transposeTimes(const Mat3<Real>& m, const Vec3<Real>& v)
{
  return v.x * m.r0 + v.y * m.r1 + v.z * m.r2;
}

}  // namespace gcsph::sph
