#pragma once
// Corrected gradient of a scalar, (7) and (10):
//   grad^c f_i = B_i sum_j V_j (f_j - f_i) grad W_ij.
// Exact for every linear f on any distribution whose neighbourhood spans 3-D (NUMERICS.md,
// "Gradient correction"); where B fell back (CorrectionTensors.hpp) it is only consistent.
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/OperatorFields.hpp"
#include "sph/PairPass.hpp"

namespace gcsph::sph {

template <class Real, SphKernel K>
struct CorrectedGradientEvaluator {
  using RealType = Real;
  struct Accumulator {
    Vec3<Real> sum;
    Real fi;
  };

  K kernel;
  parallel::Span<const Real> volumes;
  parallel::Span<const SymTensor3<Real>> b;
  parallel::Span<const Real> f;
  parallel::Span<Vec3<Real>> grad;

  GCSPH_HD Accumulator begin(Index i) const { return Accumulator{Vec3<Real>{}, f[i]}; }
  GCSPH_HD void pair(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r) const
  {
    // grad W_ij = dW/dr rij / r
    acc.sum += (volumes[j] * (f[j] - acc.fi) * kernel.dwdr(r) / r) * rij;
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const { grad[i] = b[i] * acc.sum; }
};

template <class Real, SphKernel K, class NV>
void correctedGradient(const parallel::Exec& exec, const K& kernel, const NV& nv, const OperatorFields<Real>& fields,
                       parallel::Span<const Real> f, ParticleRange range, parallel::Span<Vec3<Real>> grad)
{
  runPairPass(exec, nv, range, CorrectedGradientEvaluator<Real, K>{kernel, fields.volumes, fields.b, f, grad});
}

}  // namespace gcsph::sph
