#pragma once
// Morris et al.'s (1997) uncorrected SPH Laplacian, for comparison:
//   lap f_i = 2 sum_j V_j (f_i - f_j) (r_ij . grad W_ij) / r^2 = 2 sum_j V_j (f_i - f_j) dW/dr / r.
// It is what the corrected Laplacian (11) reduces to for a full regular support
// (Bhat = I, T = 0); it fails near walls and in disordered lattices.
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/PairPass.hpp"

namespace gcsph::sph {

template <class Real, SphKernel K>
struct MorrisLaplacianEvaluator {
  using RealType = Real;
  struct Accumulator {
    Real sum;
    Real fi;
  };

  K kernel;
  parallel::Span<const Real> volumes;
  parallel::Span<const Real> f;
  parallel::Span<Real> lap;

  GCSPH_HD Accumulator begin(Index i) const { return Accumulator{Real(0), f[i]}; }
  GCSPH_HD void pair(Accumulator& acc, Index, Index j, const Vec3<Real>& /*rij*/, Real r) const
  {
    acc.sum += Real(2) * volumes[j] * (acc.fi - f[j]) * kernel.dwdr(r) / r;
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const { lap[i] = acc.sum; }
};

template <class Real, SphKernel K, class NV>
void morrisLaplacian(const parallel::Exec& exec, const K& kernel, const NV& nv, parallel::Span<const Real> volumes,
                     parallel::Span<const Real> f, ParticleRange range, parallel::Span<Real> lap)
{
  runPairPass(exec, nv, range, MorrisLaplacianEvaluator<Real, K>{kernel, volumes, f, lap});
}

}  // namespace gcsph::sph
