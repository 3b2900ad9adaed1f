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

// A body covering the plane (its particles are not fluid: the pass reads fluid only) leaves
// the layer particles under it with fluid at the edge of their support: they take the
// Shepard form, which must carry the hydrostatic rise along the plane, rho0 g_t . (x_i -
// x_j), exactly for the hydrostatic field of a body force along the plane, and ignore the
// normal part of g (dp/dn = 0 is (27)'s condition).
TEST_F(Symmetry, ShepardFallbackCarriesTheHydrostaticRiseAlongThePlane)
{
  const double rho0 = 1000;
  const Vec3d gTangential{3.0, -9.81, 0};
  const Vec3d g = gTangential + Vec3d{0, 0, 4.0};  // n = +-z on the two planes
  auto v = pp.store.view();
  for (Index i = 0; i < n; ++i) {
    const Vec3d x = v.position[i];
    if (v.kind[i] == particles::ParticleKind::fluid && x.x < 0.6 && x.z < 0.25)
      v.kind[i] = particles::ParticleKind::solidSurface;  // the covering body
    v.rho[i] = rho0;
    v.p[i] = v.kind[i] == particles::ParticleKind::symmetry ? 0.0 : 100 + rho0 * dot(gTangential, x);
    v.velocity[i] = Vec3d{0.1, 0.2, 0};
  }
  const auto c = pp.store.cview();
  sph::SymmetryBoundaryInputs<double> in{c.kind, c.normal, c.p, c.velocity, 1e-3, c.rho, g};
  sph::symmetryBoundary<double>(parallel::Exec::cpu(), pp.kernel, pp.nv, pp.volume.cview(), in,
                                sph::ParticleRange::all(n), {pOut.view(), uOut.view(), fell.view()});
  Index shepard = 0;
  double worst = 0;
  for (Index i = 0; i < n; ++i) {
    if (c.kind[i] != particles::ParticleKind::symmetry || fell.view()[i] == 0 || c.position[i].z > 0.25)
      continue;
    ++shepard;
    worst = std::max(worst, std::abs(pOut.view()[i] - (100 + rho0 * dot(gTangential, c.position[i]))));
    EXPECT_NEAR(dot(uOut.view()[i], c.normal[i]), 0.0, 1e-12);
  }
  std::printf("symmetry Shepard fallback under a covering body: %lld particles, worst |p - p_exact| = %.3g Pa\n",
              static_cast<long long>(shepard), worst);
  EXPECT_GE(shepard, 5) << "the covered layer particles must take the Shepard form";
  EXPECT_LT(worst, 1e-9 * 1e4) << "p ~ 1e4 Pa";
}
