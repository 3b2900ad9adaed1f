#pragma once
// The correction pass: B_i (10) and Bhat_i (11) of every particle of a range, in ONE
// neighbour pass (CorrectionSums) followed by local per-particle algebra
// (gradientCorrection, laplacianCorrection), with the fallbacks counted.
//
// Inputs: volumes V_j = m_j / rho_j (computed by the caller; every particle, neighbours
// outside the range included), the kernel, a neighbour view (positions live in it).
// With settings.laplacianCorrection false, Bhat = I and (11) is not solved.
// Outputs, indexed by particle (only the range is written): B, Bhat, and a fallback flag
// per particle (bit 0: B fell back, bit 1: Bhat fell back) that may be written out as a
// diagnostic field. The returned counts must be reported in the log (NUMERICS.md,
// Diagnostics): a fallback is never silent.
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Reduce.hpp"
#include "parallel/Span.hpp"
#include "parallel/Workspace.hpp"
#include "sph/CorrectionSettings.hpp"
#include "sph/CorrectionSums.hpp"
#include "sph/GradientCorrection.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/LaplacianCorrection.hpp"
#include "sph/PairPass.hpp"
#include "sph/ParticleRange.hpp"
#include "sph/SymTensor3.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace gcsph::sph {

// Fallback counts of one correction pass.
struct CorrectionFallbacks {
  Index b = 0;
  Index bhat = 0;
};

inline constexpr std::int32_t fallbackFlagB = 1;
inline constexpr std::int32_t fallbackFlagBhat = 2;

template <class Real>
struct CorrectionOutput {
  parallel::Span<SymTensor3<Real>> b{};
  parallel::Span<SymTensor3<Real>> bhat{};
  parallel::Span<std::int32_t> fallbackFlags{};
};

template <class Real, SphKernel K>
struct CorrectionTensorsEvaluator {
  using RealType = Real;
  using Accumulator = CorrectionSums<Real>;

  K kernel;
  parallel::Span<const Real> volumes;
  CorrectionOutput<Real> out;
  Real minEigenRatioB;
  Real minPivotRatioBhat;
  bool correctLaplacian = true; // false: Bhat = I (CorrectionSettings::laplacianCorrection)

  GCSPH_HD Accumulator begin(Index) const { return Accumulator{}; }
  GCSPH_HD GCSPH_FORCEINLINE void pair(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r) const
  {
    acc.addPair(rij, r, kernel.dwdr(r), volumes[j]);
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const
  {
    const GradientCorrectionResult<Real> g = gradientCorrection(acc.binv, minEigenRatioB);
    const LaplacianCorrectionResult<Real> l =
        correctLaplacian ? laplacianCorrection(acc, g.b, minPivotRatioBhat)
                         : LaplacianCorrectionResult<Real>{SymTensor3<Real>::identity(), false, Real(1)};
    out.b[i] = g.b;
    out.bhat[i] = l.bhat;
    out.fallbackFlags[i] = (g.fallback ? fallbackFlagB : 0) | (l.fallback ? fallbackFlagBhat : 0);
  }
};

namespace detail {
struct CountFlag {
  parallel::Span<const std::int32_t> flags;
  Index begin;
  std::int32_t bit;
  GCSPH_HD Index operator()(Index k) const { return (flags[begin + k] & bit) != 0 ? 1 : 0; }
};

inline void checkCorrectionSizes(Index volumes, Index b, Index bhat, Index flags, ParticleRange range)
{
  if (range.begin < 0 || range.end > b || range.end > bhat || range.end > flags || range.end > volumes)
    throw std::invalid_argument("computeCorrectionTensors: particle range [" + std::to_string(range.begin) + ", " +
                                std::to_string(range.end) + ") exceeds the arrays (volumes " + std::to_string(volumes) +
                                ", B " + std::to_string(b) + ", Bhat " + std::to_string(bhat) + ", flags " +
                                std::to_string(flags) + ")");
}

// The evaluator of the correction pass with the case's settings (also the first part of
// CorrectionVelocityPass.hpp's fused pass: one place that reads CorrectionSettings).
template <class Real, SphKernel K>
CorrectionTensorsEvaluator<Real, K> correctionEvaluator(const K& kernel, parallel::Span<const Real> volumes,
                                                        const CorrectionOutput<Real>& out,
                                                        const CorrectionSettings& settings)
{
  return CorrectionTensorsEvaluator<Real, K>{kernel, volumes, out, static_cast<Real>(settings.minEigenRatioB),
                                             static_cast<Real>(settings.minPivotRatioBhat),
                                             settings.laplacianCorrection};
}

}  // namespace detail

// The fallbacks that a correction pass's flags record over `range`.
inline CorrectionFallbacks countCorrectionFallbacks(const parallel::Exec& exec, parallel::Span<const std::int32_t> flags,
                                                    ParticleRange range, parallel::Workspace& ws)
{
  CorrectionFallbacks counts;
  counts.b = parallel::reduceSum<Index>(exec, range.size(), detail::CountFlag{flags, range.begin, fallbackFlagB}, ws);
  counts.bhat =
      parallel::reduceSum<Index>(exec, range.size(), detail::CountFlag{flags, range.begin, fallbackFlagBhat}, ws);
  return counts;
}

// The pass alone: B, Bhat and the fallback flags, not counted (countCorrectionFallbacks
// counts them when asked: the solver does at its diagnostics, so that a stage has no host
// round trip for them).
template <class Real, SphKernel K, class NV>
void runCorrectionTensors(const parallel::Exec& exec, const K& kernel, const NV& nv, parallel::Span<const Real> volumes,
                          ParticleRange range, const CorrectionOutput<Real>& out, const CorrectionSettings& settings = {})
{
  detail::checkCorrectionSizes(volumes.size(), out.b.size(), out.bhat.size(), out.fallbackFlags.size(), range);
  runPairPass(exec, nv, range, detail::correctionEvaluator<Real>(kernel, volumes, out, settings));
}

template <class Real, SphKernel K, class NV>
CorrectionFallbacks computeCorrectionTensors(const parallel::Exec& exec, const K& kernel, const NV& nv,
                                             parallel::Span<const Real> volumes, ParticleRange range,
                                             const CorrectionOutput<Real>& out, parallel::Workspace& ws,
                                             const CorrectionSettings& settings = {})
{
  runCorrectionTensors<Real>(exec, kernel, nv, volumes, range, out, settings);
  return countCorrectionFallbacks(exec, out.fallbackFlags, range, ws);
}

}  // namespace gcsph::sph
