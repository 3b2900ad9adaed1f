#pragma once
// The uncorrected SPH gradient G_i[f] = sum_j V_j (f_j - f_i) grad W_ij (NUMERICS.md,
// "Gradient correction"), for comparison: it is exact for linear fields only where
// Binv = I (full, regular support) and fails at walls and in disordered lattices.
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/PairPass.hpp"

namespace gcsph::sph {

template <class Real, SphKernel K>
struct RawGradientEvaluator {
  using RealType = Real;
  struct Accumulator {
    Vec3<Real> sum;
    Real fi;
  };

  K kernel;
  parallel::Span<const Real> volumes;
  parallel::Span<const Real> f;
  parallel::Span<Vec3<Real>> grad;

  GCSPH_HD Accumulator begin(Index i) const { return Accumulator{Vec3<Real>{}, f[i]}; }
  GCSPH_HD void pair(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r) const
  {
    acc.sum += (volumes[j] * (f[j] - acc.fi) * kernel.dwdr(r) / r) * rij;
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const { grad[i] = acc.sum; }
};

template <class Real, SphKernel K, class NV>
void rawGradient(const parallel::Exec& exec, const K& kernel, const NV& nv, parallel::Span<const Real> volumes,
                 parallel::Span<const Real> f, ParticleRange range, parallel::Span<Vec3<Real>> grad)
{
  runPairPass(exec, nv, range, RawGradientEvaluator<Real, K>{kernel, volumes, f, grad});
}

}  // namespace gcsph::sph
