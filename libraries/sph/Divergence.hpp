#pragma once
// Corrected divergence of a vector field, (3) and (12): div^c u_i = trace(grad^c u_i)
// = sum_ac B_ac sum_j V_j (grad W_ij)_c (u_j - u_i)_a. Exact for linear u where B is.
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/Mat3.hpp"
#include "sph/OperatorFields.hpp"
#include "sph/PairPass.hpp"

namespace gcsph::sph {

template <class Real, SphKernel K>
struct DivergenceEvaluator {
  using RealType = Real;
  struct Accumulator {
    Mat3<Real> sum;
    Vec3<Real> ui;
  };

  K kernel;
  parallel::Span<const Real> volumes;
  parallel::Span<const SymTensor3<Real>> b;
  parallel::Span<const Vec3<Real>> u;
  parallel::Span<Real> div;

  GCSPH_HD Accumulator begin(Index i) const { return Accumulator{Mat3<Real>{}, u[i]}; }
  GCSPH_HD void pair(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r) const
  {
    acc.sum.addOuter((volumes[j] * kernel.dwdr(r) / r) * rij, u[j] - acc.ui);
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const { div[i] = (b[i] * acc.sum).trace(); }
};

template <class Real, SphKernel K, class NV>
void correctedDivergence(const parallel::Exec& exec, const K& kernel, const NV& nv, const OperatorFields<Real>& fields,
                         parallel::Span<const Vec3<Real>> u, ParticleRange range, parallel::Span<Real> div)
{
  runPairPass(exec, nv, range, DivergenceEvaluator<Real, K>{kernel, fields.volumes, fields.b, u, div});
}

}  // namespace gcsph::sph
