#pragma once
// The Laplacian correction Bhat_i of (11), with the index conventions of NUMERICS.md
// ("Laplacian correction"), local per-particle algebra after the correction pass:
//   Chat_cdmn = sum_j V_j r e_c e_d e_m dW_n  +  T_cdb B_ba S_amn,
// and the symmetric Bhat solves  sum_mn Bhat_mn Chat_cdmn = -delta_cd  for the 6 pairs
// c <= d (6 equations, 6 unknowns Bhat_mn, m <= n; an off-diagonal unknown appears twice
// in the sum, hence the factor 2 on its column). Solved by smallSolve (LU with partial
// pivoting in registers).
//
// Ill-conditioning: the system is judged singular when smallSolve's min|pivot|/max|entry|
// falls below minPivotRatio (default 1e-5, CorrectionSettings), or the solution is not
// finite. This happens when the neighbourhood does not resolve a quadratic in 3-D (fewer
// than 6 independent second moments: coplanar or collinear neighbours, too few of them).
// Fallback: Bhat = beta I with beta = -3 / (sum_cm Chat_ccmm), the isotropic choice that
// satisfies the trace of the 6 equations (beta = 1 on a full regular support, where
// Chat = -(1/5)(delta delta + delta delta + delta delta) and the operator is Morris'
// Laplacian); Bhat = 0 when that contraction is not negative (no second-order
// information at all): the Laplacian is then 0, never NaN.
#include "parallel/Macros.hpp"
#include "sph/CorrectionSums.hpp"
#include "sph/SmallSolve.hpp"
#include "sph/SymTensor3.hpp"
#include "sph/SymmetricMoments.hpp"
#include "sph/Unroll.hpp"

#include <cmath>

namespace gcsph::sph {

template <class Real>
struct LaplacianCorrectionResult {
  SymTensor3<Real> bhat;
  bool fallback = false;
  Real pivotRatio = Real(0);  // smallSolve's reciprocal condition estimate
};

template <class Real>
GCSPH_HD LaplacianCorrectionResult<Real> laplacianCorrection(const CorrectionSums<Real>& sums, const SymTensor3<Real>& b,
                                                             Real minPivotRatio)
{
  using moments::voigtFirst;
  using moments::voigtSecond;
  // U_{cd,a} = T_cdb B_ba, then Chat_{cd,mn} = C_cdmn + U_{cd,a} S_amn.
  Real m[6][6];
  Real rhs[6];
  Real fullContraction = Real(0);  // sum_{c,m} Chat_ccmm, for the fallback
  GCSPH_UNROLL
  for (int p = 0; p < 6; ++p) {
    const int c = voigtFirst(p), d = voigtSecond(p);
    Real u[3];
    GCSPH_UNROLL
    for (int a = 0; a < 3; ++a) u[a] = sums.T(c, d, 0) * b(0, a) + sums.T(c, d, 1) * b(1, a) + sums.T(c, d, 2) * b(2, a);
    GCSPH_UNROLL
    for (int q = 0; q < 6; ++q) {
      const int mm = voigtFirst(q), n = voigtSecond(q);
      const Real chat = sums.C(c, d, mm, n) + u[0] * sums.S(0, mm, n) + u[1] * sums.S(1, mm, n) + u[2] * sums.S(2, mm, n);
      m[p][q] = q < 3 ? chat : Real(2) * chat;
      if (p < 3 && q < 3) fullContraction += chat;
    }
    rhs[p] = p < 3 ? Real(-1) : Real(0);
  }
  const Real ratio = smallSolve<6>(m, rhs);
  const bool finite = std::isfinite(rhs[0]) && std::isfinite(rhs[1]) && std::isfinite(rhs[2]) &&
                      std::isfinite(rhs[3]) && std::isfinite(rhs[4]) && std::isfinite(rhs[5]);
  if (ratio > minPivotRatio && finite) {
    // Voigt xx yy zz xy xz yz -> SymTensor3 xx xy xz yy yz zz
    return {SymTensor3<Real>{rhs[0], rhs[3], rhs[4], rhs[1], rhs[5], rhs[2]}, false, ratio};
  }
  const Real beta = fullContraction < Real(0) ? Real(-3) / fullContraction : Real(0);
  return {beta * SymTensor3<Real>::identity(), true, ratio};
}

}  // namespace gcsph::sph
