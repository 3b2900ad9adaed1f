#pragma once
// A symmetry plane (27) (NUMERICS.md 2.5): u.n = 0 (Dirichlet), d(u_t)/dn = 0 and
// dp/dn = 0 (Neumann). For a prescribed normal derivative df/dn, (27) is
//   f_i = ( n.sum_j V_j f_j B_i grad W_ij - df/dn ) / ( n.sum_j V_j B_i grad W_ij ),
// i.e. n . grad^c f_i = df/dn solved for f_i. Here df/dn = 0 for p and for every
// component of u; the normal component of the resulting u is then removed (u.n = 0),
// which leaves the tangential components with zero normal derivative. Sums run over the
// FLUID neighbours only, with the fluid-side B accumulated in the same pass
// (FluidSideCorrection.hpp says why); results go to separate arrays. Where the
// denominator is degenerate (no fluid along the normal) the particle keeps its values and
// is flagged, as in WallPressure.hpp.
//
// Symmetry particles a body covers (NUMERICS.md and the paper are silent): a body whose
// end lies on the plane (tutorials/settlingCylinder's prism, tutorials/dkt's) covers layer
// particles. Those behind the nearest surface particle's plane are marked per step and carry
// the body surface's values (solids/CoveredSymmetryParticles.hpp, the `covered` input: they
// keep them here). Before that mask, and still for a particle beside a body's edge, the layer
// particles saw fluid only at the edge of their support, beside the body. (27)
// there divides by a denominator that is a cancellation of a few distant terms: measured
// between two such prisms touching, a particle under a prism's end with one fluid
// particle entering its support (sum_j V_j W_ij = 0.003) had den / scale = 0.001, just
// above the degenerate limit, and p = -388 Pa, and the run stopped at step 19 (the
// tensile limit). Such particles, with den below symmetryMinDenominatorRatio of its scale
// or the fluid's share of the support below symmetryMinFluidFill, take the Shepard means
// p_i = ( sum_j V_j W_ij p_j + g_t . sum_j V_j W_ij rho_j (x_i - x_j) ) / sum_j V_j W_ij
// (g_t = g_fluid - (g_fluid . n) n: the hydrostatic rise along the plane over the offset,
// as in the Shepard form of WallPressure.hpp; the normal part is left out, dp/dn = 0 being
// (27)'s condition), and u_i = sum_j V_j W_ij u_j / sum_j V_j W_ij with its normal component
// removed (their current values where no fluid is in reach), and are flagged. The pair then
// ran its 200 steps (tests/applications/gcsphSolveContactTest.sh, symmetry case). Effect on
// tutorials/settlingCylinder -quick (16 more particles take the means: its boundary fallback
// count at 1 ms went from 8 to 24): U_y(1 ms) +0.052 %,
// C_D over 0.5-1 ms -0.23 % (3128.6 -> 3121.3); a plane with fluid in front is untouched.
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/Mat3.hpp"
#include "sph/FluidSideCorrection.hpp"
#include "sph/PairPass.hpp"
#include "sph/WallPressure.hpp"

#include <cstdint>

namespace gcsph::sph {

// Whether particle i is in a covered mask (solids/CoveredSymmetryParticles.hpp; an empty
// mask: none is).
GCSPH_HD inline bool coveredAt(parallel::Span<const std::int32_t> mask, Index i)
{
  return mask.size() > 0 && mask[i] != 0;
}

template <class Real> struct SymmetryBoundaryInputs {
  parallel::Span<const particles::ParticleKind> kind{};
  parallel::Span<const Vec3<Real>> normal{};
  parallel::Span<const Real> p{};
  parallel::Span<const Vec3<Real>> u{};
  Real minEigenRatioB = Real(1e-3); // fallback of the fluid-side B (CorrectionSettings)
  parallel::Span<const Real> rho{};  // of every particle, for the Shepard form's g_t term; empty: no term
  Vec3<Real> gFluid{};               // the body force on the fluid (constant/g applyToFluid)
  // 1 where a body covers the particle (solids/CoveredSymmetryParticles.hpp): it keeps its
  // values and is no fallback; empty: none covered.
  parallel::Span<const std::int32_t> covered{};
};

template <class Real> struct SymmetryBoundaryOutput {
  parallel::Span<Real> p{};       // written for symmetry particles
  parallel::Span<Vec3<Real>> u{}; // written for symmetry particles
  parallel::Span<std::int32_t> fellBack{}; // 1 where the denominator or B fell back, else 0
};

// Below either a symmetry particle takes the Shepard means (see the header): (27)'s
// denominator relative to its scale (about 1 on a plane with fluid in front), and the
// fluid's share of its support, sum_j V_j W_ij (0.3 to 0.5 with fluid in front).
template <class Real> inline constexpr Real symmetryMinDenominatorRatio = Real(0.05);
template <class Real> inline constexpr Real symmetryMinFluidFill = Real(0.01);

template <class Real, SphKernel K> struct SymmetryBoundaryEvaluator {
  using RealType = Real;
  // The sums of (27) over the fluid neighbours, beside the fluid-side B's moments (which
  // BoundaryValues.hpp shares with (25)).
  struct Sums {
    Vec3<Real> sV; // sum_j V_j grad W_ij
    Vec3<Real> sP; // sum_j V_j p_j grad W_ij
    Mat3<Real> sU; // sum_j V_j grad W_ij (x) u_j
    Real scale;    // sum_j V_j |grad W_ij|
    Real w;        // sum_j V_j W_ij: the Shepard fallback (see the header)
    Real pw;       // sum_j V_j W_ij p_j
    Vec3<Real> uw; // sum_j V_j W_ij u_j
    Vec3<Real> rw; // sum_j V_j W_ij rho_j (x_i - x_j) (with rho given)
  };

  K kernel;
  parallel::Span<const Real> volumes;
  SymmetryBoundaryInputs<Real> in;
  SymmetryBoundaryOutput<Real> out;

  GCSPH_HD static bool handles(particles::ParticleKind k) { return k == particles::ParticleKind::symmetry; }
  // One fluid neighbour j (dw = dW/dr(r)), or its mirror image across the symmetry planes
  // normal to the axes of mirrorAxes (bit a: axis a; BoundaryValues.hpp; rij then to the
  // image, u_j reflected).
  GCSPH_HD void addFluidNeighbour(Sums& s, Index j, const Vec3<Real>& rij, Real r, Real dw, unsigned mirrorAxes = 0u) const
  {
    const Real vj = volumes[j];
    const Vec3<Real> g = (vj * dw / r) * rij;
    Vec3<Real> uj = in.u[j];
    for (int a = 0; a < 3; ++a)
      if ((mirrorAxes & (1u << a)) != 0u)
        uj[a] = -uj[a];
    s.sV += g;
    s.sP += in.p[j] * g;
    s.sU.addOuter(g, uj);
    s.scale -= vj * dw;
    const Real vw = vj * kernel.w(r);
    s.w += vw;
    s.pw += vw * in.p[j];
    s.uw += vw * uj;
    if (in.rho.size() > 0)
      s.rw += (vw * in.rho[j]) * rij;
  }
  // p_i and u_i by (27) from the sums and the fluid-side moments (or the fallback).
  GCSPH_HD void finishSums(Index i, const Sums& s, const FluidSideMoments<Real>& side) const
  {
    if (coveredAt(in.covered, i)) { // its body surface's values stay
      out.p[i] = in.p[i];
      out.u[i] = in.u[i];
      out.fellBack[i] = 0;
      return;
    }
    const Vec3<Real> n = in.normal[i];
    const GradientCorrectionResult<Real> b = side.correction(in.minEigenRatioB);
    const Vec3<Real> bn = b.b * n;
    const Real den = dot(bn, s.sV);
    if (!(den > symmetryMinDenominatorRatio<Real> * s.scale) || s.w < symmetryMinFluidFill<Real>) {
      if (s.w > Real(0)) { // the Shepard means (see the header)
        const Vec3<Real> gt = in.gFluid - dot(in.gFluid, n) * n;
        out.p[i] = (s.pw + dot(gt, s.rw)) / s.w;
        const Vec3<Real> u = (Real(1) / s.w) * s.uw;
        out.u[i] = u - dot(u, n) * n;
      } else {
        out.p[i] = in.p[i];
        out.u[i] = in.u[i];
      }
      out.fellBack[i] = 1;
      return;
    }
    const Real invDen = Real(1) / den;
    out.p[i] = dot(bn, s.sP) * invDen;
    const Vec3<Real> u = transposeTimes(s.sU, bn) * invDen; // u_b = sum_a (B n)_a sU_ab / den
    out.u[i] = u - dot(u, n) * n;
    out.fellBack[i] = b.fallback ? 1 : 0;
  }
};

// (27) for the symmetry particles of `range`; other particles are untouched.
// volumes: V = m / rho of every particle (only the fluid's are read).
template <class Real, SphKernel K, class NV>
void symmetryBoundary(const parallel::Exec& exec, const K& kernel, const NV& nv, parallel::Span<const Real> volumes,
                      const SymmetryBoundaryInputs<Real>& in, ParticleRange range,
                      const SymmetryBoundaryOutput<Real>& out)
{
  runPairPass(exec, nv, range, FluidSidePass<SymmetryBoundaryEvaluator<Real, K>>{{kernel, volumes, in, out}});
}

} // namespace gcsph::sph
