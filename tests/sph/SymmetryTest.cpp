// The symmetry plane (27): for fields with zero normal derivative (a pressure and a
// velocity linear along the plane, constant across it, with no normal component) the
// symmetry particles must get exactly the field's values; a normal velocity component of
// the neighbours must not leak into the symmetry particle (u.n = 0).
#include "FluidStepTestSupport.hpp"
#include "sph/SymmetryBoundary.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace gcsph;

namespace {

constexpr double delta0 = 0.1;

geometry::BoxDomain slab()
{
  // Walls at x and y, symmetry planes at z = 0 and z = 0.5.
  geometry::BoxDomain d = test::boxDomain({0, 0, 0}, {1, 1, 0.5}, geometry::FaceCondition::noSlip);
  d.faces[4].type = d.faces[5].type = geometry::FaceCondition::symmetry;
  return d;
}

struct Symmetry : ::testing::Test {
  test::PreparedParticles pp{test::boxStore(slab(), delta0, 1000), test::periodicBox(slab()), delta0};
  Index n = pp.store.size();
  parallel::DeviceArray<double> pOut{parallel::Backend::cpu, n};
  parallel::DeviceArray<Vec3d> uOut{parallel::Backend::cpu, n};
  parallel::DeviceArray<std::int32_t> fell{parallel::Backend::cpu, n};

  void sweep()
  {
    const auto c = pp.store.cview();
    sph::symmetryBoundary<double>(parallel::Exec::cpu(), pp.kernel, pp.nv, pp.volume.cview(),
                                  {c.kind, c.normal, c.p, c.velocity}, sph::ParticleRange::all(n),
                                  {pOut.view(), uOut.view(), fell.view()});
  }
  // Symmetry face particles away from the walls (their neighbourhood is the plane's own).
  bool interiorSymmetry(Index i) const
  {
    const auto c = pp.store.cview();
    const Vec3d x = c.position[i];
    return c.kind[i] == particles::ParticleKind::symmetry && x.x > 0.3 && x.x < 0.7 && x.y > 0.3 && x.y < 0.7;
  }
};

double pressure(const Vec3d& x)
{
  return 100 + 20 * x.x - 30 * x.y;
}
Vec3d velocity(const Vec3d& x)
{
  return Vec3d{0.5 + 0.3 * x.x - 0.2 * x.y, -0.1 + 0.4 * x.x + 0.1 * x.y, 0};
}

} // namespace

TEST_F(Symmetry, ReproducesFieldsWithZeroNormalDerivative)
{
  auto v = pp.store.view();
  for (Index i = 0; i < n; ++i) {
    // Wrong values on the symmetry particles: (27) reads the fluid neighbours only.
    v.p[i] = v.kind[i] == particles::ParticleKind::symmetry ? 0.0 : pressure(v.position[i]);
    v.velocity[i] = v.kind[i] == particles::ParticleKind::symmetry ? Vec3d{} : velocity(v.position[i]);
  }
  sweep();
  Index checked = 0;
  double worstP = 0, worstU = 0;
  for (Index i = 0; i < n; ++i) {
    if (!interiorSymmetry(i))
      continue;
    ++checked;
    ASSERT_EQ(fell.view()[i], 0);
    worstP = std::max(worstP, std::abs(pOut.view()[i] - pressure(v.position[i])));
    worstU = std::max(worstU, norm(uOut.view()[i] - velocity(v.position[i])));
  }
  EXPECT_GE(checked, 18); // 3 x 3 sites on each of the two planes
  EXPECT_LT(worstP, 1e-10) << "p values ~100";
  EXPECT_LT(worstU, 1e-12) << "u values ~1";
}

TEST_F(Symmetry, RemovesTheNormalVelocity)
{
  auto v = pp.store.view();
  for (Index i = 0; i < n; ++i)
    v.velocity[i] = Vec3d{0.2, -0.1, 0.7};
  sweep();
  for (Index i = 0; i < n; ++i) {
    if (v.kind[i] != particles::ParticleKind::symmetry)
      continue;
    const Vec3d u = uOut.view()[i];
    EXPECT_NEAR(dot(u, v.normal[i]), 0.0, 1e-12) << i;
    if (interiorSymmetry(i)) {
      EXPECT_NEAR(u.x, 0.2, 1e-9);
      EXPECT_NEAR(u.y, -0.1, 1e-9);
    }
  }
}
