// Corrected gradient, vector gradient and divergence: exact for random LINEAR fields at the
// configurations (a)-(f) (NUMERICS.md, "Gradient correction"), relative 1e-10 in double and
// 1e-4 in float; the raw gradient fails (> 1e-2) wherever Binv is not the identity. On
// CUDA the same input runs and is compared with the CPU result.
#include "common/Backends.hpp"
#include "sph/common/ExactnessCases.hpp"
#include "sph/common/OperatorRun.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace gcsph::test {
namespace {

class GradientExactness : public ::testing::TestWithParam<parallel::Backend> {};

template <class Real>
void checkGradient(parallel::Backend backend)
{
  const double tol = exactTolerance<Real>();
  std::uint32_t seed = 100;
  for (const ParticleSet& set : exactnessSets()) {
    const PolynomialFields fields = PolynomialFields::random(seed++, false, probeCentroid(set));
    const FieldInput in = fields.sample(set);
    const OperatorResults<Real> r = runOperators<Real>(set, backend, in, set.delta0);
    double errGrad = 0, errRaw = 0, errVec = 0, errDiv = 0;
    for (Index i = 0; i < set.probeCount; ++i) {
      const Vec3d exact = fields.f.gradient(set.positions[i]);
      errGrad = std::max(errGrad, relativeError(r.grad[i].template cast<double>(), exact));
      errRaw = std::max(errRaw, relativeError(r.rawGrad[i].template cast<double>(), exact));
      double div = 0;
      for (int b = 0; b < 3; ++b) {
        const Vec3d exactColumn = fields.u[b].gradient(set.positions[i]);
        errVec = std::max(errVec, relativeError(r.vectorGrad[i].column(b).template cast<double>(), exactColumn));
        div += exactColumn[b];
      }
      errDiv = std::max(errDiv, relativeError(static_cast<double>(r.div[i]), div, 1.0));
    }
    std::printf("[%s %s] %-18s probes %3d  grad %.2e  vectorGrad %.2e  div %.2e  raw %.2e  fallbacks B %d Bhat %d\n",
                std::string(parallel::backendName(backend)).c_str(), sizeof(Real) == 8 ? "double" : "float",
                set.name.c_str(), set.probeCount, errGrad, errVec, errDiv, errRaw, r.fallbacks.b, r.fallbacks.bhat);
    EXPECT_EQ(r.fallbacks.b, 0) << set.name;
    EXPECT_LT(errGrad, tol) << set.name;
    EXPECT_LT(errVec, tol) << set.name;
    EXPECT_LT(errDiv, tol) << set.name;
    // The raw gradient is only consistent where Binv = I (a full regular support).
    if (set.name != "regularInterior") {
      EXPECT_GT(errRaw, 1e-2) << set.name;
    }

    if (backend == parallel::Backend::cuda) {
      const OperatorResults<Real> cpu = runOperators<Real>(set, parallel::Backend::cpu, in, set.delta0);
      for (Index i = 0; i < set.probeCount; ++i) {
        EXPECT_LT(relativeError(r.grad[i].template cast<double>(), cpu.grad[i].template cast<double>()), tol) << set.name;
        EXPECT_LT(relativeError(static_cast<double>(r.div[i]), static_cast<double>(cpu.div[i]), 1.0), tol) << set.name;
      }
    }
  }
}

TEST_P(GradientExactness, LinearFieldsDouble)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkGradient<double>(GetParam());
}

TEST_P(GradientExactness, LinearFieldsFloat)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkGradient<float>(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Backends, GradientExactness, ::testing::ValuesIn(allBackends()), backendParamName);

}  // namespace
}  // namespace gcsph::test
