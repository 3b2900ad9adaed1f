#pragma once
// The gradient correction of a boundary particle from its FLUID neighbours only:
//   Binv_i = - sum_{j fluid} V_j r_ij (x) grad W_ij,   B_i = inverse(Binv_i)   ((10), one-sided),
// accumulated inside the passes of the boundary values (25) and (27) themselves
// (WallPressure.hpp, SymmetryBoundary.hpp), which sum over the fluid neighbours only: B
// only multiplies their sums at the end (n . B x = (B n) . x), so no separate pass and no
// stored B are needed. The values stay exact for linear fields: the fluid side of a
// boundary particle spans 3-D (a half-space at a face, a quarter at an edge).
//
// Why not all neighbours, as NUMERICS.md's (25) reads: the boundary values then depend on
// one another, and one Jacobi sweep per stage is a time-lagged iteration of that coupled
// system that need not converge. In the cavity at delta0 = 0.05 (nu = 0.05) a wall
// particle at an edge with a symmetry plane and its symmetry neighbours doubled their
// pressure every step until NaN (8.8e3 -> 1.6e5 Pa in four steps, the fluid beside them
// quiet). From the fluid side every boundary value is an explicit function of fluid values.
// Fallback: gradientCorrection's (too few or coplanar fluid neighbours); the caller flags it.
#include "parallel/Macros.hpp"
#include "parallel/Vec3.hpp"
#include "sph/GradientCorrection.hpp"
#include "sph/SymTensor3.hpp"

namespace gcsph::sph {

template <class Real> struct FluidSideMoments {
  SymTensor3<Real> binv{};

  // One fluid neighbour j at rij = x_i - x_j, r = |rij| > 0: - V_j dW/dr r e (x) e.
  GCSPH_HD void add(const Vec3<Real>& rij, Real r, Real dwdr, Real vj)
  {
    binv.addOuter(-vj * dwdr * r, rij * (Real(1) / r));
  }
  GCSPH_HD GradientCorrectionResult<Real> correction(Real minEigenRatio) const
  {
    return gradientCorrection(binv, minEigenRatio);
  }
};

} // namespace gcsph::sph
