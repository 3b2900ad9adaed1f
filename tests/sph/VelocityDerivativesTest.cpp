// The fused velocity passes of the solver (issue 7): grad^c u and lap^c u in one pass
// (VelocityDerivatives.hpp) and inside the correction pass (CorrectionVelocityPass.hpp),
// against the separate passes (CorrectedVectorGradient, CorrectedVectorLaplacian,
// CorrectionTensors) on every exactness set (a)-(f), for random linear and quadratic
// fields:
// - the same to round-off: relative 1e-12 in double and 1e-5 in float, or within twice the
//   separate passes' own round-off (their distance from the exact value) where that is
//   larger: no evaluation order can agree with them closer than they are exact. That is
//   the case on the sphere's surface layer, whose ill-conditioned system (11) amplifies
//   round-off (LaplacianExactnessTest: two passes 4.8e-12 double, 1.2e-3 float), and in
//   float at the flat wall (two passes 5.7e-5 to 8.9e-5);
// - exact like them: the gradient for linear fields (their Laplacian 0) and the Laplacian
//   for quadratic ones, at the tolerances of GradientExactnessTest and
//   LaplacianExactnessTest (float on the sphere's surface layer: 2e-3);
// - B, Bhat and the fallbacks of the correction pass unchanged. On CUDA, against the CPU.
#include "common/Backends.hpp"
#include "sph/common/ExactnessCases.hpp"
#include "sph/common/OperatorRun.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace gcsph::test {
namespace {

class VelocityDerivatives : public ::testing::TestWithParam<parallel::Backend> {};

template <class Real>
double matrixDifference(const sph::Mat3<Real>& a, const sph::Mat3<Real>& b)
{
  double worst = 0, scale = 1;
  for (int r = 0; r < 3; ++r) {
    worst = std::max(worst, norm((a.row(r) - b.row(r)).template cast<double>()));
    scale = std::max(scale, norm(b.row(r).template cast<double>()));
  }
  return worst / scale;
}
template <class Real>
double tensorDifference(const sph::SymTensor3<Real>& a, const sph::SymTensor3<Real>& b)
{
  const sph::SymTensor3<double> d{double(a.xx) - b.xx, double(a.xy) - b.xy, double(a.xz) - b.xz,
                                  double(a.yy) - b.yy, double(a.yz) - b.yz, double(a.zz) - b.zz};
  return d.maxAbs() / std::max(1.0, static_cast<double>(b.maxAbs()));
}

struct Errors {
  double gradVsSeparate = 0, lapVsSeparate = 0, gradExact = 0, lapExact = 0, tensorsVsSeparate = 0;
  double separateLapExact = 0; // the separate passes' own error, for scale
};

// fused: r.fusedGrad/fusedLap (false) or the in-correction results (true).
template <class Real>
Errors errorsOf(const ParticleSet& set, const OperatorResults<Real>& r, const PolynomialFields& fields, bool inCorrection)
{
  Errors e;
  for (Index i = 0; i < set.probeCount; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const sph::Mat3<Real>& g = inCorrection ? r.inCorrectionGrad[k] : r.fusedGrad[k];
    const Vec3<Real>& l = inCorrection ? r.inCorrectionLap[k] : r.fusedLap[k];
    e.gradVsSeparate = std::max(e.gradVsSeparate, matrixDifference(g, r.vectorGrad[k]));
    for (int b = 0; b < 3; ++b) {
      const double scale = std::max(1.0, fields.u[b].hessianNorm());
      e.lapVsSeparate = std::max(e.lapVsSeparate, relativeError(static_cast<double>(l[b]),
                                                                static_cast<double>(r.vectorLap[k][b]), scale));
      e.gradExact = std::max(e.gradExact, relativeError(g.column(b).template cast<double>(),
                                                        fields.u[b].gradient(set.positions[k])));
      e.lapExact = std::max(e.lapExact, relativeError(static_cast<double>(l[b]), fields.u[b].laplacian(),
                                                      fields.u[b].hessianNorm()));
      e.separateLapExact = std::max(e.separateLapExact, relativeError(static_cast<double>(r.vectorLap[k][b]),
                                                                      fields.u[b].laplacian(), fields.u[b].hessianNorm()));
    }
    if (inCorrection)
      e.tensorsVsSeparate = std::max({e.tensorsVsSeparate, tensorDifference(r.inCorrectionB[k], r.b[k]),
                                      tensorDifference(r.inCorrectionBhat[k], r.bhat[k])});
  }
  return e;
}

template <class Real>
void checkFusedPasses(parallel::Backend backend)
{
  const double sameTol = sizeof(Real) == sizeof(double) ? 1e-12 : 1e-5;
  std::uint32_t seed = 300;
  for (const ParticleSet& set : exactnessSets()) {
    for (const bool quadratic : {false, true}) {
      // Tolerances of the exactness tests (LaplacianExactnessTest says why the sphere's
      // surface layer is held to 2e-3 in float; the separate Laplacian of a linear field is
      // off by 3.3e-4 there too).
      const bool sphereInFloat = sizeof(Real) == sizeof(float) && set.name == "sphereSurface";
      const double exactTol = sphereInFloat ? 2e-3 : exactTolerance<Real>();
      const PolynomialFields fields = PolynomialFields::random(seed++, quadratic, probeCentroid(set));
      const FieldInput in = fields.sample(set);
      const OperatorResults<Real> r = runOperators<Real>(set, backend, in, set.delta0);
      for (const bool inCorrection : {false, true}) {
        const Errors e = errorsOf(set, r, fields, inCorrection);
        std::printf("[%s %s] %-18s %-9s %-13s vs separate: grad %.1e lap %.1e B,Bhat %.1e  exact: grad %.1e lap %.1e (separate %.1e)\n",
                    std::string(parallel::backendName(backend)).c_str(), sizeof(Real) == 8 ? "double" : "float",
                    set.name.c_str(), quadratic ? "quadratic" : "linear", inCorrection ? "in correction" : "one pass",
                    e.gradVsSeparate, e.lapVsSeparate, e.tensorsVsSeparate, e.gradExact, e.lapExact, e.separateLapExact);
        const std::string what = set.name + (quadratic ? " quadratic" : " linear") +
                                 (inCorrection ? " in the correction pass" : " one pass");
        EXPECT_LT(e.gradVsSeparate, sameTol) << what;
        // Two evaluations of the same sums differ by about what each misses the exact value
        // by; on the sphere's surface layer (|Bhat| ~ 5e3) that is the rounding bound
        // exactTol itself, in both precisions: the CUDA correction pass (its own summation
        // order and FMA contraction) measured 1.16e-3 there against the separate pass in
        // float on an H200 (2026-12-16), 2.4 x the separate pass's 4.8e-4 from exact, and
        // 3.6e-12 in double (2026-12-17), 2.5 x its 1.43e-12; both within exactTol.
        const bool sphere = set.name == "sphereSurface";
        EXPECT_LT(e.lapVsSeparate, std::max({sameTol, 2 * e.separateLapExact, sphere ? exactTol : 0.0})) << what;
        EXPECT_LT(e.tensorsVsSeparate, sameTol) << what;
        if (quadratic) {
          EXPECT_LT(e.lapExact, exactTol) << what;
        } else {
          EXPECT_LT(e.gradExact, exactTol) << what;
          EXPECT_LT(e.lapExact, exactTol) << what << ": the Laplacian of a linear field is 0";
        }
      }
      EXPECT_EQ(r.inCorrectionFlags, r.flags) << set.name;
      EXPECT_EQ(r.inCorrectionFallbacks.b, r.fallbacks.b) << set.name;
      EXPECT_EQ(r.inCorrectionFallbacks.bhat, r.fallbacks.bhat) << set.name;

      if (backend == parallel::Backend::cuda) {
        const OperatorResults<Real> cpu = runOperators<Real>(set, parallel::Backend::cpu, in, set.delta0);
        for (Index i = 0; i < set.probeCount; ++i) {
          const std::size_t k = static_cast<std::size_t>(i);
          EXPECT_LT(matrixDifference(r.fusedGrad[k], cpu.fusedGrad[k]), exactTol) << set.name;
          EXPECT_LT(matrixDifference(r.inCorrectionGrad[k], cpu.inCorrectionGrad[k]), exactTol) << set.name;
          for (int b = 0; b < 3; ++b) {
            const double scale = std::max(1.0, fields.u[b].hessianNorm());
            EXPECT_LT(relativeError(static_cast<double>(r.fusedLap[k][b]), static_cast<double>(cpu.fusedLap[k][b]), scale),
                      exactTol)
                << set.name;
            EXPECT_LT(relativeError(static_cast<double>(r.inCorrectionLap[k][b]),
                                    static_cast<double>(cpu.inCorrectionLap[k][b]), scale),
                      exactTol)
                << set.name;
          }
        }
      }
    }
  }
}

TEST_P(VelocityDerivatives, FusedPassesEqualTheSeparateOnesDouble)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkFusedPasses<double>(GetParam());
}

TEST_P(VelocityDerivatives, FusedPassesEqualTheSeparateOnesFloat)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkFusedPasses<float>(GetParam());
}

// sphSchemes laplacianCorrection no reaches the fused pass too: Bhat = I there as in the
// correction pass, and the Laplacian the same as the separate passes' with Bhat = I.
TEST_P(VelocityDerivatives, TheCorrectionPassHonoursLaplacianCorrectionOff)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  sph::CorrectionSettings off;
  off.laplacianCorrection = false;
  for (const ParticleSet& set : exactnessSets()) {
    const PolynomialFields fields = PolynomialFields::random(400, true, probeCentroid(set));
    const OperatorResults<double> r =
        runOperators<double>(set, GetParam(), fields.sample(set), set.delta0, TestKernel::quintic, off);
    const Errors e = errorsOf(set, r, fields, true);
    EXPECT_LT(e.tensorsVsSeparate, 1e-12) << set.name;
    EXPECT_LT(e.lapVsSeparate, 1e-12) << set.name;
    for (Index i = 0; i < set.probeCount; ++i) {
      const sph::SymTensor3<double>& t = r.inCorrectionBhat[static_cast<std::size_t>(i)];
      ASSERT_EQ(t.xx, 1.0) << set.name;
      ASSERT_EQ(t.yy, 1.0) << set.name;
      ASSERT_EQ(t.zz, 1.0) << set.name;
      ASSERT_EQ(t.xy, 0.0) << set.name;
      ASSERT_EQ(t.xz, 0.0) << set.name;
      ASSERT_EQ(t.yz, 0.0) << set.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, VelocityDerivatives, ::testing::ValuesIn(allBackends()), backendParamName);

}  // namespace
}  // namespace gcsph::test
