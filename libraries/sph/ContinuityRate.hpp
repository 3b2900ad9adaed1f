#pragma once
// The continuity equation (12) with the mass correction (14)-(16) (NUMERICS.md,
// "Governing equations" and "Mass correction"), for the fluid particles:
//   d rho_i/dt = - rho_i [ div^c u_i - Gamma dt ( L1_i - L2_i ) ],
//   div^c u_i = trace(grad^c u_i),
//   L1_i = 2 sum_j V_j ( 2 (p_i - p_j) / ((rho_i + rho_j) r) - e_ij . a_i ) Bhat_i : (e_ij (x) grad W_ij),
//   L2_i = sum_j V_j (a_j - a_i) . B_i grad W_ij,
// with a_i = grad^c p_i / rho_i (NUMERICS.md's fix of the paper's misprint: the paper
// drops the 1/rho_i). Gamma = 0 gives (12) alone.
//
// Two neighbour passes share the work (issue 7):
// - L1 needs a_i of the particle itself only, so it is summed in the pass that sums
//   grad^c p (PressureGradient.hpp), split so that a_i, known only at that pass's end,
//   enters last (MassCorrectionL1Sums below);
// - L2 needs a_j of every neighbour, so a must be known for EVERY particle first: it is the
//   pass of this file (continuityRate), which reads V_j and a_j per neighbour, and L1,
//   grad^c u of its own particle.
// Particles that are not fluid get 0 (their density follows from the boundary conditions).
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/MirrorPlanes.hpp"
#include "sph/Mat3.hpp"
#include "sph/OperatorFields.hpp"
#include "sph/PairPass.hpp"
#include "sph/SymTensor3.hpp"

namespace gcsph::sph {

// L1 of (14) from one walk in which a_i is not yet known: with
// w_j = 2 V_j dW/dr e^T Bhat_i e (Bhat : (e (x) grad W) = dW/dr e^T Bhat e),
//   L1_i = sum_j w_j 2 (p_i - p_j) / ((rho_i + rho_j) r)  -  a_i . sum_j w_j e_ij.
// Both sums are kept in double: they are of the size |grad p| / rho sum_j |w_j| each and
// cancel to L1 (the reason of VelocityDerivatives.hpp's double sums, the same split).
template <class Real> struct MassCorrectionL1Sums {
  double pressure = 0; // sum_j w_j 2 (p_i - p_j) / ((rho_i + rho_j) r)
  Vec3<double> moment{}; // sum_j w_j e_ij

  // One neighbour j: e = e_ij, r = |r_ij|, dwdr = dW/dr(r), vj = V_j.
  GCSPH_HD void add(const Vec3<Real>& e, Real r, Real dwdr, Real vj, const SymTensor3<Real>& bhati, Real pi, Real pj,
                    Real rhoi, Real rhoj)
  {
    const Real w = Real(2) * vj * dwdr * bhati.quadraticForm(e);
    pressure += static_cast<double>(w * (Real(2) * (pi - pj) / ((rhoi + rhoj) * r)));
    moment += (w * e).template cast<double>();
  }
  GCSPH_HD Real value(const Vec3<Real>& ai) const
  {
    return static_cast<Real>(pressure - dot(moment, ai.template cast<double>()));
  }
};

template <class Real> struct ContinuityRateInputs {
  parallel::Span<const particles::ParticleKind> kind{};
  parallel::Span<const Real> rho{};
  parallel::Span<const Mat3<Real>> gradU{}; // (grad^c u)_ab = d u_b / d x_a
  parallel::Span<const Vec3<Real>> accel{}; // a = grad^c p / rho, every particle
  parallel::Span<const Real> l1{};          // L1 of (14) (PressureGradient.hpp), the fluid
  Real Gamma = Real(0);                     // (14); 0: plain (12)
  Real dt = Real(0);                        // the time step of (14)
};

template <class Real, SphKernel K> struct ContinuityRateEvaluator {
  using RealType = Real;
  struct Accumulator {
    Real l2;
    Vec3<Real> ai;
    SymTensor3<Real> bi;
    bool active;
  };

  K kernel;
  OperatorFields<Real> fields;
  ContinuityRateInputs<Real> in;
  parallel::Span<Real> drhodt;

  GCSPH_HD Accumulator begin(Index i) const
  {
    const bool active = in.kind[i] == particles::ParticleKind::fluid && in.Gamma != Real(0);
    return Accumulator{Real(0), in.accel[i], fields.b[i], active};
  }
  GCSPH_HD void pair(Accumulator& acc, Index i, Index j, const Vec3<Real>& rij, Real r) const
  {
    pairMirrored(acc, i, j, rij, r, 0u);
  }
  // j's mirror image (MirroredNeighbourView.hpp): a_j reflected along mirrorAxes.
  GCSPH_HD void pairMirrored(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r, unsigned mirrorAxes) const
  {
    const Vec3<Real> gradW = (kernel.dwdr(r) / r) * rij;
    acc.l2 += fields.volumes[j] * dot(acc.bi * gradW, reflected(in.accel[j], mirrorAxes) - acc.ai);
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const
  {
    if (in.kind[i] != particles::ParticleKind::fluid) {
      drhodt[i] = Real(0);
      return;
    }
    const Real divU = in.gradU[i].trace();
    const Real l1 = acc.active ? in.l1[i] : Real(0);
    drhodt[i] = -in.rho[i] * (divU - in.Gamma * in.dt * (l1 - acc.l2));
  }
};

// d rho / dt of every fluid particle of `range` (0 for the others).
template <class Real, SphKernel K, class NV>
void continuityRate(const parallel::Exec& exec, const K& kernel, const NV& nv, const OperatorFields<Real>& fields,
                    const ContinuityRateInputs<Real>& in, ParticleRange range, parallel::Span<Real> drhodt)
{
  runPairPass(exec, nv, range, ContinuityRateEvaluator<Real, K>{kernel, fields, in, drhodt});
}

} // namespace gcsph::sph
