#pragma once
// The correction pass (CorrectionTensors.hpp: B (10), Bhat (11), fallbacks) with the
// velocity's corrected gradient (12) and Laplacian (11)+(13) in the SAME neighbour walk
// (issue 7): one walk per stage fewer than the correction pass followed by
// VelocityDerivatives.hpp. B and Bhat are per particle and known only in finish(), so the
// velocity's sums must not contain them. With w_j = 2 V_j dW/dr e^T Bhat_i e
// (VelocityDerivatives.hpp) and e^T Bhat e = sum_mn Bhat_mn e_m e_n:
//   A = sum_j w_j (u_i - u_j)/r = 2 sum_mn Bhat_mn M_mn,  M_mn = sum_j V_j dW/dr e_m e_n (u_i - u_j)/r,
//   c = sum_j w_j e_ij         = 2 sum_mn Bhat_mn S_amn    (S of CorrectionSums (11), summed anyway),
//   G = B sum_j V_j grad W_ij (x) (u_j - u_i),   lap^c u_i = A - G^T c.
// Accumulators: the correction's 41 (CorrectionSums) + 9 (raw G) + 18 (M: the 6 index pairs
// m <= n times 3 components, in double, as A and c of VelocityDerivatives.hpp, which says
// why) = 68 numbers, 86 32-bit words for float; against 41, then 9 + 6 in a second walk.
// c comes from S as CorrectionSums holds it (float for float): measured, the float
// Laplacian stays within the exactness tolerances but closer to them than the two-pass
// evaluation (tests/sph/VelocityDerivativesTest.cpp prints both).
// The correction part is CorrectionTensorsEvaluator's own (its accumulator type, its
// pair sums, its finish), so B, Bhat and the flags are those of computeCorrectionTensors.
#include "parallel/Exec.hpp"
#include "parallel/Reduce.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "parallel/Workspace.hpp"
#include "sph/CorrectionTensors.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/MirrorPlanes.hpp"
#include "sph/Mat3.hpp"
#include "sph/PairPass.hpp"
#include "sph/SymTensor3.hpp"
#include "sph/SymmetricMoments.hpp"
#include "sph/Unroll.hpp"
#include "sph/VelocityDerivatives.hpp"

namespace gcsph::sph {

template <class Real, SphKernel K> struct CorrectionVelocityEvaluator {
  using RealType = Real;
  using Correction = CorrectionTensorsEvaluator<Real, K>;
  struct Accumulator {
    typename Correction::Accumulator sums;
    Mat3<Real> g;      // sum_j V_j grad W_ij (x) (u_j - u_i), before B
    Vec3<double> m[6]; // M_mn for the Voigt pairs xx yy zz xy xz yz
    Vec3<Real> ui;
  };

  Correction correction;
  parallel::Span<const Vec3<Real>> u;
  VelocityDerivativesOutput<Real> out;

  GCSPH_HD Accumulator begin(Index i) const { return Accumulator{correction.begin(i), Mat3<Real>{}, {}, u[i]}; }
  GCSPH_HD GCSPH_FORCEINLINE void pair(Accumulator& acc, Index i, Index j, const Vec3<Real>& rij, Real r) const
  {
    pairMirrored(acc, i, j, rij, r, 0u);
  }
  // j's mirror image (MirroredNeighbourView.hpp): u_j reflected along mirrorAxes.
  GCSPH_HD GCSPH_FORCEINLINE void pairMirrored(Accumulator& acc, Index i, Index j, const Vec3<Real>& rij, Real r,
                                               unsigned mirrorAxes) const
  {
    correction.pair(acc.sums, i, j, rij, r);
    const Real vj = correction.volumes[j];
    const Real dw = correction.kernel.dwdr(r);
    const Vec3<Real> du = reflected(u[j], mirrorAxes) - acc.ui;
    acc.g.addOuter((vj * dw / r) * rij, du);
    const Vec3<Real> e = rij * (Real(1) / r);
    const Vec3<Real> q = (-vj * dw / r) * du; // V_j dW/dr (u_i - u_j) / r
    GCSPH_UNROLL
    for (int p = 0; p < 6; ++p)
      acc.m[p] += ((e[moments::voigtFirst(p)] * e[moments::voigtSecond(p)]) * q).template cast<double>();
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const
  {
    correction.finish(i, acc.sums); // B, Bhat, flags
    const SymTensor3<Real> b = correction.out.b[i];
    const SymTensor3<Real> bhat = correction.out.bhat[i];
    const Mat3<Real> g = b * acc.g;
    Vec3<double> a{}, c{};
    GCSPH_UNROLL
    for (int p = 0; p < 6; ++p) {
      const int mm = moments::voigtFirst(p), n = moments::voigtSecond(p);
      const double k = (p < 3 ? 2.0 : 4.0) * static_cast<double>(bhat(mm, n)); // off-diagonals twice
      a += k * acc.m[p];
      c += k * Vec3<double>{static_cast<double>(acc.sums.S(0, mm, n)), static_cast<double>(acc.sums.S(1, mm, n)),
                            static_cast<double>(acc.sums.S(2, mm, n))};
    }
    out.grad[i] = g;
    out.lap[i] = separatedLaplacian(a, c, g);
  }
};

// runCorrectionTensors (same arguments and outputs, the flags not counted) plus grad^c u
// and lap^c u of the range.
template <class Real, SphKernel K, class NV>
void runCorrectionWithVelocity(const parallel::Exec& exec, const K& kernel, const NV& nv,
                               parallel::Span<const Real> volumes, ParticleRange range,
                               const CorrectionOutput<Real>& out, parallel::Span<const Vec3<Real>> u,
                               const VelocityDerivativesOutput<Real>& velocity, const CorrectionSettings& settings = {})
{
  detail::checkCorrectionSizes(volumes.size(), out.b.size(), out.bhat.size(), out.fallbackFlags.size(), range);
  // The correction's own evaluator, settings and all (laplacianCorrection no: Bhat = I).
  runPairPass(exec, nv, range,
              CorrectionVelocityEvaluator<Real, K>{detail::correctionEvaluator<Real>(kernel, volumes, out, settings), u,
                                                   velocity});
}

// The same, the fallbacks counted (computeCorrectionTensors's counterpart).
template <class Real, SphKernel K, class NV>
CorrectionFallbacks computeCorrectionWithVelocity(const parallel::Exec& exec, const K& kernel, const NV& nv,
                                                  parallel::Span<const Real> volumes, ParticleRange range,
                                                  const CorrectionOutput<Real>& out, parallel::Span<const Vec3<Real>> u,
                                                  const VelocityDerivativesOutput<Real>& velocity,
                                                  parallel::Workspace& ws, const CorrectionSettings& settings = {})
{
  runCorrectionWithVelocity<Real>(exec, kernel, nv, volumes, range, out, u, velocity, settings);
  return countCorrectionFallbacks(exec, out.fallbackFlags, range, ws);
}

} // namespace gcsph::sph
