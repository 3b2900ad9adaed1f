#pragma once
// The gradient correction of the boundary particles from their FLUID neighbours only:
//   Binv_i = - sum_{j fluid} V_j r_ij (x) grad W_ij,   B_i = inverse(Binv_i)   ((10), one-sided),
// for every wall, solid-surface and symmetry particle i (fluid particles are untouched).
// With it the boundary values (25) and (27) are computed from the fluid alone
// (WallPressure.hpp, SymmetryBoundary.hpp) and stay exact for linear fields: the fluid side
// of a boundary particle spans 3-D (a half-space at a face, a quarter at an edge).
//
// Why not all neighbours, as NUMERICS.md's (25) reads: the boundary values then depend on
// one another, and one Jacobi sweep per stage is a time-lagged iteration of that coupled
// system that need not converge. In the cavity at delta0 = 0.05 (nu = 0.05) a wall
// particle at an edge with a symmetry plane and its symmetry neighbours doubled their
// pressure every step until NaN (8.8e3 -> 1.6e5 Pa in four steps, the fluid beside them
// quiet). From the fluid side every boundary value is an explicit function of fluid values.
// Fallback: gradientCorrection's (too few or coplanar fluid neighbours), flagged per particle.
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/GradientCorrection.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/PairPass.hpp"
#include "sph/SymTensor3.hpp"

#include <cstdint>

namespace gcsph::sph {

template <class Real> struct FluidSideCorrectionOutput {
  parallel::Span<SymTensor3<Real>> b{};    // written for the boundary particles
  parallel::Span<std::int32_t> fellBack{}; // 1 where B fell back, else 0 (boundary particles)
};

template <class Real, SphKernel K> struct FluidSideCorrectionEvaluator {
  using RealType = Real;
  struct Accumulator {
    SymTensor3<Real> binv;
    bool active;
  };

  K kernel;
  parallel::Span<const Real> volumes;
  parallel::Span<const particles::ParticleKind> kind;
  Real minEigenRatio;
  FluidSideCorrectionOutput<Real> out;

  GCSPH_HD Accumulator begin(Index i) const
  {
    return Accumulator{SymTensor3<Real>{}, kind[i] != particles::ParticleKind::fluid};
  }
  GCSPH_HD void pair(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r) const
  {
    if (!acc.active || kind[j] != particles::ParticleKind::fluid)
      return;
    // - V_j r_ij (x) grad W_ij = - V_j dW/dr r e (x) e.
    acc.binv.addOuter(-volumes[j] * kernel.dwdr(r) * r, rij * (Real(1) / r));
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const
  {
    if (!acc.active)
      return;
    const GradientCorrectionResult<Real> g = gradientCorrection(acc.binv, minEigenRatio);
    out.b[i] = g.b;
    out.fellBack[i] = g.fallback ? 1 : 0;
  }
};

// B from the fluid side for the boundary particles of `range`.
template <class Real, SphKernel K, class NV>
void fluidSideCorrection(const parallel::Exec& exec, const K& kernel, const NV& nv, parallel::Span<const Real> volumes,
                         parallel::Span<const particles::ParticleKind> kind, Real minEigenRatio, ParticleRange range,
                         const FluidSideCorrectionOutput<Real>& out)
{
  runPairPass(exec, nv, range, FluidSideCorrectionEvaluator<Real, K>{kernel, volumes, kind, minEigenRatio, out});
}

} // namespace gcsph::sph
