#pragma once
// The gradient correction matrix B_i = inverse(Binv_i) of (10), with the per-particle
// ill-conditioning fallback of NUMERICS.md ("Gradient correction").
//
// Binv_i = - sum_j V_j r_ij (x) grad W_ij = sum_j V_j (-dW/dr) r e e is symmetric positive
// semi-definite. It is judged ill-conditioned when its smallest eigenvalue is below
// minEigenRatio times its mean eigenvalue trace/3 (default 1e-3, CorrectionSettings): the
// neighbourhood then (nearly) fails to span 3-D (one neighbour, coplanar or collinear
// neighbours), and inverting would amplify round-off by more than 1/minEigenRatio.
// Fallback: B = I / (trace(Binv)/3), the isotropic scaling that matches Binv's mean
// eigenvalue (exact for a full regular support, where Binv = I); B = 0 when the particle
// has no neighbour at all (trace 0): its gradient is then 0, never NaN.
#include "parallel/Macros.hpp"
#include "sph/SymTensor3.hpp"

namespace gcsph::sph {

template <class Real>
struct GradientCorrectionResult {
  SymTensor3<Real> b;
  bool fallback = false;
};

template <class Real>
GCSPH_HD GradientCorrectionResult<Real> gradientCorrection(const SymTensor3<Real>& binv, Real minEigenRatio)
{
  const Real meanEigen = binv.trace() / Real(3);
  if (!(meanEigen > Real(0))) return {SymTensor3<Real>::zero(), true};
  const Real lambdaMin = binv.smallestEigenvalue();
  if (!(lambdaMin > minEigenRatio * meanEigen)) return {(Real(1) / meanEigen) * SymTensor3<Real>::identity(), true};
  return {binv.inverse(), false};
}

}  // namespace gcsph::sph
