#pragma once
// The Neumann pressure of wall and solid-surface particles (25) (NUMERICS.md 2.5):
//   p_i = ( n.sum_j V_j (p_j/rho_j) B_i grad W_ij - n.(nu lap^c u)_i - n.g_fluid + n.(du/dt)_i )
//         / ( n.sum_j (V_j/rho_j) B_i grad W_ij ),
// the momentum equation projected on the wall normal n_i, with grad p / rho discretised as
// sum_j V_j (p_j - p_i) / rho_j B_i grad W_ij. Sums run over the FLUID neighbours only, and
// B_i is the fluid-side B accumulated in the same pass (FluidSideCorrection.hpp, which says
// why: summed over boundary neighbours too, the boundary values form a coupled system whose
// one-sweep Jacobi iteration diverged at an edge of the cavity). The result is written to a
// separate array: the pass reads no value it writes. (du/dt)_i is the wall's own
// acceleration: 0 for a fixed or uniformly moving wall (an empty span), (33) on a solid.
// Fallback: where the denominator is not clearly positive (a boundary particle that sees
// no fluid along its normal) the particle keeps its current pressure; where the fluid-side
// B falls back (gradientCorrection) its fallback B is used. Both are flagged (`fellBack`)
// for the caller to count.
//
// Solid-surface particles without fluid in front (NUMERICS.md and the paper are silent):
// where two bodies touch, or a body touches a wall, the surface particles near the contact
// see fluid only beside them, in the wedges that open from the contact. (25) is then a
// one-sided extrapolation along n from fluid lying across n, with weights of both signs
// far above one, and the body's acceleration enters it with the same large gain: measured
// on two 12-sided prisms (r = 2 delta0) touching in fluid at rest, the pair's loads pushed
// it along its own acceleration, growing 2.5x per step (diverged at step 2 to 6; the loop
// of CoupledSolver.hpp, "Stability", with a gain far above one). Such a particle takes the
// Shepard form of the same condition (Adami, Hu and Adams 2012, J. Comput. Phys. 231, eq. 27):
//   p_i = ( sum_j V_j W_ij p_j + (g_fluid - (du/dt)_i) . sum_j V_j W_ij rho_j (x_i - x_j) ) / sum_j V_j W_ij,
// a convex mean of the fluid's pressures plus the hydrostatic and inertial rise over the
// offset, which keeps the touching pair stable (tests/applications/gcsphSolveContactTest.sh,
// which fails without it). "Without fluid in front" is either of: the fluid fills less than
// solidSurfaceMinFluidFill of its support (sum_j V_j W_ij; about 0.3 for a flat face with
// the fill's delta0/2 gap, 0.5 for a half-space; measured 0.005 near the touching vertices,
// where the fluid lies at the support's edge), or the fluid's W-weighted mean offset along
// n, n . sum_j V_j W_ij (x_j - x_i) / sum_j V_j W_ij, is below solidSurfaceMinFluidOffset R
// (0.183 R for a half-space in front of a flat face; the fluid beside the touching vertices
// of prisms shorter than the slab, with fluid past their ends). It is flagged as a fallback
// (the run's boundary fallback count). Walls keep (25) always (they do not move, so no loop
// runs through them; the cavity's results are unchanged); the settling cylinder's quick
// run is unchanged too (C_D 3128.58), none of its surface particles meeting either test.
// Not cured by it: the same prisms spanning a slab between symmetry planes, touching,
// still diverge at step 19 (a symmetry-layer particle under a prism's end; ARCHITECTURE.md,
// "DEM contact").
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/FluidSideCorrection.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/PairPass.hpp"
#include "sph/WallViscousTerm.hpp"

#include <cstdint>

namespace gcsph::sph {

template <class Real> struct WallPressureInputs {
  parallel::Span<const particles::ParticleKind> kind{};
  parallel::Span<const Vec3<Real>> normal{}; // unit, into the fluid
  parallel::Span<const Real> rho{};
  parallel::Span<const Real> p{};
  parallel::Span<const Vec3<Real>> lapU{};      // lap^c u of every particle
  parallel::Span<const Vec3<Real>> wallAccel{}; // (du/dt)_i; empty: 0
  Real nu = Real(0);
  Vec3<Real> gFluid{};
  Real minEigenRatioB = Real(1e-3); // fallback of the fluid-side B (CorrectionSettings)
  WallViscousTerm viscous = WallViscousTerm::boundary;
};

template <class Real> struct WallPressureOutput {
  parallel::Span<Real> p{};                // written for wall and solid-surface particles
  parallel::Span<std::int32_t> fellBack{}; // 1 where the denominator or B fell back, else 0
};

// Relative size below which the denominator of (25) is taken as degenerate.
template <class Real> inline constexpr Real wallPressureMinDenominatorRatio = Real(1e-3);
// The tests of "without fluid in front" (see the header): the W-weighted mean offset of a
// solid-surface particle's fluid neighbours along its normal, in support radii (0.6 of the
// 0.183 R of a half-space), and the fluid's share of its support (a tenth of a half-space's).
template <class Real> inline constexpr Real solidSurfaceMinFluidOffset = Real(0.11);
template <class Real> inline constexpr Real solidSurfaceMinFluidFill = Real(0.05);

template <class Real, SphKernel K> struct WallPressureEvaluator {
  using RealType = Real;
  // The sums of (25) over the fluid neighbours, beside the fluid-side B's moments (which
  // BoundaryValues.hpp shares with (27)).
  struct Sums {
    Vec3<Real> num; // sum_j V_j p_j / rho_j grad W_ij
    Vec3<Real> den; // sum_j V_j / rho_j grad W_ij
    Real scale;     // sum_j V_j / rho_j |grad W_ij|
    Vec3<Real> lap; // sum_j V_j W_ij lap^c u_j (fluidMean)
    Real w;         // sum_j V_j W_ij (fluidMean, the Shepard form and its test)
    Real pw;        // sum_j V_j W_ij p_j (the Shepard form, see the header)
    Vec3<Real> rw;  // sum_j V_j W_ij rho_j (x_i - x_j)
    Vec3<Real> rn;  // sum_j V_j W_ij (x_i - x_j)
  };

  K kernel;
  parallel::Span<const Real> volumes;
  WallPressureInputs<Real> in;
  WallPressureOutput<Real> out;

  GCSPH_HD static bool handles(particles::ParticleKind k)
  {
    return k == particles::ParticleKind::wall || k == particles::ParticleKind::solidSurface;
  }
  // One fluid neighbour j (dw = dW/dr(r)), or its mirror image across the symmetry planes
  // normal to the axes of mirrorAxes (bit a: axis a; rij then to the image; lap^c u_j reflected).
  GCSPH_HD void addFluidNeighbour(Sums& s, Index j, const Vec3<Real>& rij, Real r, Real dw, unsigned mirrorAxes = 0u) const
  {
    const Real w = volumes[j] / in.rho[j];
    const Vec3<Real> gradW = (dw / r) * rij;
    s.num += (w * in.p[j]) * gradW;
    s.den += w * gradW;
    s.scale -= w * dw; // dw <= 0
    const Real vw = volumes[j] * kernel.w(r);
    s.pw += vw * in.p[j];
    s.w += vw;
    s.rw += (vw * in.rho[j]) * rij;
    s.rn += vw * rij;
    if (in.viscous == WallViscousTerm::fluidMean) {
      Vec3<Real> lap = in.lapU[j];
      for (int a = 0; a < 3; ++a)
        if ((mirrorAxes & (1u << a)) != 0u)
          lap[a] = -lap[a];
      s.lap += vw * lap;
    }
  }
  // p_i by (25) from the sums and the fluid-side moments (or the fallback), written out.
  GCSPH_HD void finishSums(Index i, const Sums& s, const FluidSideMoments<Real>& side) const
  {
    const Vec3<Real> n = in.normal[i];
    const GradientCorrectionResult<Real> b = side.correction(in.minEigenRatioB);
    const Vec3<Real> bn = b.b * n; // n . B x = (B n) . x, B symmetric
    const Real den = dot(bn, s.den);
    // A solid-surface particle without fluid in front: the Shepard form (see the header).
    if (in.kind[i] == particles::ParticleKind::solidSurface && s.w > Real(0) &&
        (s.w < solidSurfaceMinFluidFill<Real> ||
         -dot(n, s.rn) < solidSurfaceMinFluidOffset<Real> * kernel.supportRadius() * s.w)) {
      Vec3<Real> ga = in.gFluid;
      if (in.wallAccel.size() > 0)
        ga -= in.wallAccel[i];
      out.p[i] = (s.pw + dot(ga, s.rw)) / s.w;
      out.fellBack[i] = 1;
      return;
    }
    if (!(den > wallPressureMinDenominatorRatio<Real> * s.scale)) {
      out.p[i] = in.p[i];
      out.fellBack[i] = 1;
      return;
    }
    Real lapN = Real(0);
    if (in.viscous == WallViscousTerm::boundary)
      lapN = dot(n, in.lapU[i]);
    else if (in.viscous == WallViscousTerm::fluidMean && s.w > Real(0))
      lapN = dot(n, s.lap) / s.w;
    Real rhs = dot(bn, s.num) - in.nu * lapN - dot(n, in.gFluid);
    if (in.wallAccel.size() > 0)
      rhs += dot(n, in.wallAccel[i]);
    out.p[i] = rhs / den;
    out.fellBack[i] = b.fallback ? 1 : 0;
  }
};

// (25) for the wall and solid-surface particles of `range`; other particles are untouched.
// volumes: V = m / rho of every particle (only the fluid's are read).
template <class Real, SphKernel K, class NV>
void wallPressure(const parallel::Exec& exec, const K& kernel, const NV& nv, parallel::Span<const Real> volumes,
                  const WallPressureInputs<Real>& in, ParticleRange range, const WallPressureOutput<Real>& out)
{
  runPairPass(exec, nv, range, FluidSidePass<WallPressureEvaluator<Real, K>>{{kernel, volumes, in, out}});
}

} // namespace gcsph::sph
