#pragma once
// CorrectionSums<Real>: everything the correction tensors B (10) and Bhat (11) need from
// the neighbours of one particle, accumulated in ONE neighbour pass (NUMERICS.md,
// "Laplacian correction", storage hint). With dW = grad W_ij = dW/dr e_ij:
//   binv  = Binv_i = - sum_j V_j r_ij (x) dW               (10)   6 numbers
//   t     = T_cdb  =   sum_j V_j r_c r_d dW_b               (11)  10 numbers
//   s     = S_amn  =   sum_j V_j e_a e_m dW_n               (11)  10 numbers
//   c     = first term of Chat_cdmn = sum_j V_j r e_c e_d e_m dW_n   15 numbers
// Because dW || e_ij, T and S are FULLY symmetric (not only in their first two slots), so
// they take 10 numbers each instead of 18 (SymmetricMoments.hpp): 41 accumulators in all.
#include "parallel/Macros.hpp"
#include "parallel/Vec3.hpp"
#include "sph/SymTensor3.hpp"
#include "sph/SymmetricMoments.hpp"
#include "sph/Unroll.hpp"

namespace gcsph::sph {

template <class Real>
struct CorrectionSums {
  SymTensor3<Real> binv{};
  Real t[10]{};
  Real s[10]{};
  Real c[15]{};

  // One neighbour j at rij = x_i - x_j, r = |rij| > 0, dwdr = dW/dr(r), volume vj.
  GCSPH_HD GCSPH_FORCEINLINE void addPair(const Vec3<Real>& rij, Real r, Real dwdr, Real vj)
  {
    const Vec3<Real> e = rij * (Real(1) / r);
    const Real wS = vj * dwdr;  // weight of e e e in S
    const Real wC = wS * r;     // weight of e e e e in Chat; -wC is that of e e in Binv
    const Real wT = wC * r;     // weight of e e e in T
    binv.addOuter(-wC, e);
    GCSPH_UNROLL
    for (int k = 0; k < 10; ++k) {
      const Real m = e[moments::tuple3(k, 0)] * e[moments::tuple3(k, 1)] * e[moments::tuple3(k, 2)];
      s[k] += wS * m;
      t[k] += wT * m;
    }
    GCSPH_UNROLL
    for (int k = 0; k < 15; ++k) {
      c[k] += wC * e[moments::tuple4(k, 0)] * e[moments::tuple4(k, 1)] * e[moments::tuple4(k, 2)] *
              e[moments::tuple4(k, 3)];
    }
  }

  GCSPH_HD constexpr Real T(int c0, int d, int b) const { return t[moments::index3(c0, d, b)]; }
  GCSPH_HD constexpr Real S(int a, int m, int n) const { return s[moments::index3(a, m, n)]; }
  GCSPH_HD constexpr Real C(int c0, int d, int m, int n) const { return c[moments::index4(c0, d, m, n)]; }
};

}  // namespace gcsph::sph
