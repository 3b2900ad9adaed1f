#pragma once
// The continuity equation (12) with the mass correction (14)-(16) (NUMERICS.md,
// "Governing equations" and "Mass correction"), for the fluid particles:
//   d rho_i/dt = - rho_i [ div^c u_i - Gamma dt ( L1_i - L2_i ) ],
//   div^c u_i = trace(grad^c u_i),
//   L1_i = 2 sum_j V_j ( 2 (p_i - p_j) / ((rho_i + rho_j) r) - e_ij . a_i ) Bhat_i : (e_ij (x) grad W_ij),
//   L2_i = sum_j V_j (a_j - a_i) . B_i grad W_ij,
// with a_i = grad^c p_i / rho_i (NUMERICS.md's fix of the paper's misprint: the paper
// drops the 1/rho_i). a must be known for EVERY particle before this pass (L2 reads a_j of
// the neighbours), grad^c u for the particles of the pass. Gamma = 0 gives (12) alone.
// Particles that are not fluid get 0 (their density follows from the boundary conditions).
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/Mat3.hpp"
#include "sph/OperatorFields.hpp"
#include "sph/PairPass.hpp"
#include "sph/SymTensor3.hpp"

namespace gcsph::sph {

template <class Real> struct ContinuityRateInputs {
  parallel::Span<const particles::ParticleKind> kind{};
  parallel::Span<const Real> rho{};
  parallel::Span<const Real> p{};
  parallel::Span<const Mat3<Real>> gradU{}; // (grad^c u)_ab = d u_b / d x_a
  parallel::Span<const Vec3<Real>> accel{}; // a = grad^c p / rho, every particle
  Real Gamma = Real(0);                     // (14); 0: plain (12)
  Real dt = Real(0);                        // the time step of (14)
};

template <class Real, SphKernel K> struct ContinuityRateEvaluator {
  using RealType = Real;
  struct Accumulator {
    Real l1;
    Real l2;
    Real rhoi, pi;
    Vec3<Real> ai;
    SymTensor3<Real> bi, bhati;
    bool active;
  };

  K kernel;
  OperatorFields<Real> fields;
  ContinuityRateInputs<Real> in;
  parallel::Span<Real> drhodt;

  GCSPH_HD Accumulator begin(Index i) const
  {
    const bool active = in.kind[i] == particles::ParticleKind::fluid && in.Gamma != Real(0);
    return Accumulator{Real(0), Real(0), in.rho[i], in.p[i], in.accel[i], fields.b[i], fields.bhat[i], active};
  }
  GCSPH_HD void pair(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r) const
  {
    if (!acc.active)
      return;
    const Real invR = Real(1) / r;
    const Vec3<Real> e = rij * invR;
    const Real dw = kernel.dwdr(r);
    const Real vj = fields.volumes[j];
    // Bhat : (e (x) grad W) = dW/dr e^T Bhat e, since grad W = dW/dr e.
    const Real s = Real(2) * (acc.pi - in.p[j]) / ((acc.rhoi + in.rho[j]) * r) - dot(e, acc.ai);
    acc.l1 += Real(2) * vj * s * dw * acc.bhati.quadraticForm(e);
    acc.l2 += vj * dot(acc.bi * (dw * e), in.accel[j] - acc.ai);
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const
  {
    if (in.kind[i] != particles::ParticleKind::fluid) {
      drhodt[i] = Real(0);
      return;
    }
    const Real divU = in.gradU[i].trace();
    drhodt[i] = -acc.rhoi * (divU - in.Gamma * in.dt * (acc.l1 - acc.l2));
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
