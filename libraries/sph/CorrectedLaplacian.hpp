#pragma once
// Corrected Laplacian of a scalar, (8) and (11) (NUMERICS.md, "Laplacian correction"):
//   lap^c f_i = sum_mn Bhat_mn A_mn,
//   A_i = 2 sum_j V_j ( (f_i - f_j)/r - e_ij . grad^c f_i ) e_ij (x) grad W_ij.
// Since grad W_ij = dW/dr e_ij, Bhat : (e (x) grad W) = dW/dr e^T Bhat e, so the pass
// accumulates one scalar. grad^c f_i must come from correctedGradient with the same B
// (its second-order error is what Chat's second term corrects). Exact for every quadratic
// f where the neighbourhood resolves it (Bhat did not fall back).
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/OperatorFields.hpp"
#include "sph/PairPass.hpp"

namespace gcsph::sph {

template <class Real, SphKernel K>
struct CorrectedLaplacianEvaluator {
  using RealType = Real;
  struct Accumulator {
    Real sum;
    Real fi;
    Vec3<Real> gradFi;
    SymTensor3<Real> bhat;
  };

  K kernel;
  parallel::Span<const Real> volumes;
  parallel::Span<const SymTensor3<Real>> bhat;
  parallel::Span<const Real> f;
  parallel::Span<const Vec3<Real>> gradF;
  parallel::Span<Real> lap;

  GCSPH_HD Accumulator begin(Index i) const { return Accumulator{Real(0), f[i], gradF[i], bhat[i]}; }
  GCSPH_HD void pair(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r) const
  {
    const Real invR = Real(1) / r;
    const Vec3<Real> e = rij * invR;
    const Real s = (acc.fi - f[j]) * invR - dot(e, acc.gradFi);
    acc.sum += Real(2) * volumes[j] * s * kernel.dwdr(r) * acc.bhat.quadraticForm(e);
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const { lap[i] = acc.sum; }
};

template <class Real, SphKernel K, class NV>
void correctedLaplacian(const parallel::Exec& exec, const K& kernel, const NV& nv, const OperatorFields<Real>& fields,
                        parallel::Span<const Real> f, parallel::Span<const Vec3<Real>> gradF, ParticleRange range,
                        parallel::Span<Real> lap)
{
  runPairPass(exec, nv, range, CorrectedLaplacianEvaluator<Real, K>{kernel, fields.volumes, fields.bhat, f, gradF, lap});
}

}  // namespace gcsph::sph
