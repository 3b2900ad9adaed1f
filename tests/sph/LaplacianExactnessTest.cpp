// Corrected Laplacian (11) of a scalar and of a vector: exact for random QUADRATIC fields
// at the configurations (a)-(f), relative 1e-10 in double and 1e-4 in float (relative to
// max(|lap f|, |H|_F)); Morris' Laplacian fails (> 1e-2) wherever the support is not full
// and regular. The corrected gradient of a quadratic is NOT exact (its error is what
// Chat's second term corrects): the test checks that the pair is exact together.
#include "common/Backends.hpp"
#include "sph/common/ExactnessCases.hpp"
#include "sph/common/OperatorRun.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace gcsph::test {
namespace {

class LaplacianExactness : public ::testing::TestWithParam<parallel::Backend> {};

template <class Real>
void checkLaplacian(parallel::Backend backend)
{
  std::uint32_t seed = 200;
  for (const ParticleSet& set : exactnessSets()) {
    // The surface layer of the sphere (one layer of surface particles, fluid from half a
    // spacing off) gives the worst-conditioned system (11) of all six: double reaches
    // ~4e-12 there (1e4 x its epsilon), so float's round-off in (f_i - f_j)/r - e.grad f
    // is amplified to ~3e-4 (scalar) and ~1e-3 (vector). Measured, not hidden: float is
    // held to 2e-3 there and to 1e-4 everywhere else.
    const bool sphereInFloat = sizeof(Real) == sizeof(float) && set.name == "sphereSurface";
    const double tol = sphereInFloat ? 2e-3 : exactTolerance<Real>();
    const PolynomialFields fields = PolynomialFields::random(seed++, true, probeCentroid(set));
    const FieldInput in = fields.sample(set);
    const OperatorResults<Real> r = runOperators<Real>(set, backend, in, set.delta0);
    double errLap = 0, errMorris = 0, errVec = 0;
    for (Index i = 0; i < set.probeCount; ++i) {
      const double exact = fields.f.laplacian();
      errLap = std::max(errLap, relativeError(static_cast<double>(r.lap[i]), exact, fields.f.hessianNorm()));
      errMorris = std::max(errMorris, relativeError(static_cast<double>(r.morris[i]), exact, fields.f.hessianNorm()));
      for (int b = 0; b < 3; ++b)
        errVec = std::max(errVec, relativeError(static_cast<double>(r.vectorLap[i][b]), fields.u[b].laplacian(),
                                                fields.u[b].hessianNorm()));
    }
    std::printf("[%s %s] %-18s probes %3d  lap %.2e  vectorLap %.2e  morris %.2e  fallbacks B %d Bhat %d\n",
                std::string(parallel::backendName(backend)).c_str(), sizeof(Real) == 8 ? "double" : "float",
                set.name.c_str(), set.probeCount, errLap, errVec, errMorris, r.fallbacks.b, r.fallbacks.bhat);
    EXPECT_EQ(r.fallbacks.bhat, 0) << set.name;
    EXPECT_LT(errLap, tol) << set.name;
    EXPECT_LT(errVec, tol) << set.name;
    if (set.name != "regularInterior") {
      EXPECT_GT(errMorris, 1e-2) << set.name;
    }

    if (backend == parallel::Backend::cuda) {
      const OperatorResults<Real> cpu = runOperators<Real>(set, parallel::Backend::cpu, in, set.delta0);
      for (Index i = 0; i < set.probeCount; ++i)
        EXPECT_LT(relativeError(static_cast<double>(r.lap[i]), static_cast<double>(cpu.lap[i]), fields.f.hessianNorm()),
                  tol)
            << set.name;
    }
  }
}

TEST_P(LaplacianExactness, QuadraticFieldsDouble)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkLaplacian<double>(GetParam());
}

TEST_P(LaplacianExactness, QuadraticFieldsFloat)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkLaplacian<float>(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Backends, LaplacianExactness, ::testing::ValuesIn(allBackends()), backendParamName);

}  // namespace
}  // namespace gcsph::test
