// Degenerate neighbourhoods (one neighbour, coplanar or collinear neighbours, none at all):
// the B and Bhat fallbacks (GradientCorrection.hpp, LaplacianCorrection.hpp) are taken,
// counted separately, flagged per particle, and every result stays finite. A healthy
// neighbourhood next to them takes no fallback.
#include "common/Backends.hpp"
#include "sph/common/ExactnessCases.hpp"
#include "sph/common/OperatorRun.hpp"
#include "sph/common/ParticleSets.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gcsph::test {
namespace {

class DegenerateNeighbourhood : public ::testing::TestWithParam<parallel::Backend> {};

template <class Real>
void checkDegenerate(parallel::Backend backend)
{
  ParticleSet lonely;
  lonely.name = "noNeighbour";
  lonely.positions = {Vec3d{0, 0, 0}, Vec3d{10, 0, 0}};
  lonely.volumes = {1, 1};
  lonely.probeCount = 2;
  for (const ParticleSet& set : {isolatedPair(), coplanarLayer(), collinearRow(), lonely}) {
    const PolynomialFields fields = PolynomialFields::random(5, true, Vec3d{});
    const OperatorResults<Real> r = runOperators<Real>(set, backend, fields.sample(set), set.delta0);
    EXPECT_EQ(r.fallbacks.b, set.probeCount) << set.name;
    EXPECT_EQ(r.fallbacks.bhat, set.probeCount) << set.name;
    for (Index i = 0; i < set.probeCount; ++i) {
      EXPECT_EQ(r.flags[i], sph::fallbackFlagB | sph::fallbackFlagBhat) << set.name << " particle " << i;
      const Real values[] = {r.b[i].xx, r.b[i].yz, r.bhat[i].xx, r.bhat[i].xy, r.grad[i].x, r.grad[i].y,
                             r.grad[i].z, r.lap[i], r.div[i], r.vectorLap[i].x, r.vectorLap[i].z};
      for (Real v : values) EXPECT_TRUE(std::isfinite(v)) << set.name << " particle " << i;
    }
  }
  // Collinear neighbours: B is the isotropic fallback I / (trace(Binv)/3).
  const ParticleSet row = collinearRow();
  const OperatorResults<Real> r = runOperators<Real>(row, backend, PolynomialFields::random(9, false, Vec3d{}).sample(row), 1);
  for (Index i = 0; i < row.probeCount; ++i) {
    EXPECT_GT(r.b[i].xx, Real(0));
    EXPECT_EQ(r.b[i].xx, r.b[i].yy);  // B = I / (trace(Binv)/3)
    EXPECT_EQ(r.b[i].xy, Real(0));
  }
  // The healthy interior next to the degenerate sets: no fallback at all.
  const ParticleSet good = disorderedInterior();
  const OperatorResults<Real> g = runOperators<Real>(good, backend, PolynomialFields::random(3, true, Vec3d{}).sample(good), 1);
  EXPECT_EQ(g.fallbacks.b, 0);
  EXPECT_EQ(g.fallbacks.bhat, 0);
}

TEST_P(DegenerateNeighbourhood, FallbacksCountedAndFiniteDouble)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkDegenerate<double>(GetParam());
}

TEST_P(DegenerateNeighbourhood, FallbacksCountedAndFiniteFloat)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkDegenerate<float>(GetParam());
}

TEST(DegenerateNeighbourhood, NoNeighbourGivesZeroOperators)
{
  ParticleSet lonely;
  lonely.name = "noNeighbour";
  lonely.positions = {Vec3d{0, 0, 0}, Vec3d{10, 0, 0}};
  lonely.volumes = {1, 1};
  lonely.probeCount = 2;
  const OperatorResults<double> r =
      runOperators<double>(lonely, parallel::Backend::cpu, PolynomialFields::random(4, true, Vec3d{}).sample(lonely), 1);
  for (Index i = 0; i < 2; ++i) {
    EXPECT_EQ(r.b[i].trace(), 0.0);
    EXPECT_EQ(r.bhat[i].trace(), 0.0);
    EXPECT_EQ(norm(r.grad[i]), 0.0);
    EXPECT_EQ(r.lap[i], 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, DegenerateNeighbourhood, ::testing::ValuesIn(allBackends()), backendParamName);

}  // namespace
}  // namespace gcsph::test
