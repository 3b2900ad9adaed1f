#pragma once
// Corrected Laplacian of a vector field, component by component (NUMERICS.md (11), (13)):
//   (lap^c u_i)_b = 2 sum_j V_j ( (u_i - u_j)_b / r - (e_ij . grad^c u_i)_b ) dW/dr e^T Bhat_i e,
// with (e . grad^c u)_b = sum_a e_a (grad^c u)_ab (Mat3 convention d u_b / d x_a).
// nu times this is the viscous term (13).
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/Mat3.hpp"
#include "sph/OperatorFields.hpp"
#include "sph/PairPass.hpp"

namespace gcsph::sph {

template <class Real, SphKernel K>
struct CorrectedVectorLaplacianEvaluator {
  using RealType = Real;
  struct Accumulator {
    Vec3<Real> sum;
    Vec3<Real> ui;
    Mat3<Real> gradUi;
    SymTensor3<Real> bhat;
  };

  K kernel;
  parallel::Span<const Real> volumes;
  parallel::Span<const SymTensor3<Real>> bhat;
  parallel::Span<const Vec3<Real>> u;
  parallel::Span<const Mat3<Real>> gradU;
  parallel::Span<Vec3<Real>> lap;

  GCSPH_HD Accumulator begin(Index i) const { return Accumulator{Vec3<Real>{}, u[i], gradU[i], bhat[i]}; }
  GCSPH_HD void pair(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r) const
  {
    const Real invR = Real(1) / r;
    const Vec3<Real> e = rij * invR;
    const Vec3<Real> s = (acc.ui - u[j]) * invR - transposeTimes(acc.gradUi, e);
    acc.sum += (Real(2) * volumes[j] * kernel.dwdr(r) * acc.bhat.quadraticForm(e)) * s;
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const { lap[i] = acc.sum; }
};

template <class Real, SphKernel K, class NV>
void correctedVectorLaplacian(const parallel::Exec& exec, const K& kernel, const NV& nv,
                              const OperatorFields<Real>& fields, parallel::Span<const Vec3<Real>> u,
                              parallel::Span<const Mat3<Real>> gradU, ParticleRange range,
                              parallel::Span<Vec3<Real>> lap)
{
  runPairPass(exec, nv, range,
              CorrectedVectorLaplacianEvaluator<Real, K>{kernel, fields.volumes, fields.bhat, u, gradU, lap});
}

}  // namespace gcsph::sph
