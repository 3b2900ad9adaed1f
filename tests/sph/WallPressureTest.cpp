// The wall pressure (25): a fluid at rest under a body force in a closed box has the
// hydrostatic pressure p = rho0 g (H - y); the walls must reproduce it (and the fluid's
// corrected pressure gradient must then be rho0 g), and give 0 for a fluid at rest
// without body force. Wrong wall pressures must not matter: (25) is evaluated from the
// fluid neighbours only, with the fluid-side B; a wall without fluid support keeps its
// pressure and is flagged.
#include "sph/WallPressure.hpp"

#include "FluidStepTestSupport.hpp"
#include "sph/CorrectedGradient.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <vector>

using namespace gcsph;

namespace {

constexpr double rho0 = 1000, g = 9.81, delta0 = 0.1, H = 1.0;

struct Hydrostatic : ::testing::Test {
  test::PreparedParticles pp{
      test::boxStore(test::boxDomain({0, 0, 0}, {1, H, 1}, geometry::FaceCondition::noSlip), delta0, rho0),
      test::periodicBox(test::boxDomain({0, 0, 0}, {1, H, 1}, geometry::FaceCondition::noSlip)), delta0};
  Index n = pp.store.size();
  parallel::DeviceArray<Vec3d> lapU{parallel::Backend::cpu, n};
  parallel::DeviceArray<double> pOut{parallel::Backend::cpu, n};
  parallel::DeviceArray<std::int32_t> fell{parallel::Backend::cpu, n};

  // The fluid at rest has lap u = 0 (DeviceArray does not zero its memory: uninitialised,
  // the wall's n.(nu lap u) term read garbage and the exact-zero check failed at one thread).
  Hydrostatic() { lapU.zero(); }

  static double exact(const Vec3d& x) { return rho0 * g * (H - x.y); }

  void sweep(Vec3d gFluid, sph::WallViscousTerm viscous = sph::WallViscousTerm::boundary)
  {
    const auto c = pp.store.cview();
    sph::wallPressure<double>(parallel::Exec::cpu(), pp.kernel, pp.nv, pp.volume.cview(),
                              {c.kind, c.normal, c.rho, c.p, lapU.cview(), {}, 0.01, gFluid, 1e-3, viscous},
                              sph::ParticleRange::all(n), {pOut.view(), fell.view()});
  }
};

} // namespace

TEST_F(Hydrostatic, WallsReproduceTheHydrostaticPressure)
{
  auto v = pp.store.view();
  for (Index i = 0; i < n; ++i)
    v.p[i] = exact(v.position[i]);
  ASSERT_EQ(pp.fallbacks.b, 0);
  sweep({0, -g, 0});
  double worst = 0;
  Index walls = 0;
  for (Index i = 0; i < n; ++i) {
    if (v.kind[i] != particles::ParticleKind::wall)
      continue;
    ++walls;
    ASSERT_EQ(fell.view()[i], 0) << "wall particle " << i;
    worst = std::max(worst, std::abs(pOut.view()[i] - exact(v.position[i])));
  }
  EXPECT_GT(walls, 700);
  EXPECT_LT(worst, 1e-9 * rho0 * g * H) << "max |p - rho0 g (H - y)| over the walls";

  // The fluid's corrected gradient with those wall values: -rho0 g e_y.
  parallel::DeviceArray<Vec3d> gradP(parallel::Backend::cpu, n);
  sph::correctedGradient<double>(parallel::Exec::cpu(), pp.kernel, pp.nv, pp.fields(), pOut.cview(),
                                 sph::ParticleRange::all(n), gradP.view());
  // pOut holds the wall values only; fluid values are the exact ones.
  for (Index i = 0; i < n; ++i)
    if (v.kind[i] == particles::ParticleKind::fluid)
      pOut.view()[i] = v.p[i];
  sph::correctedGradient<double>(parallel::Exec::cpu(), pp.kernel, pp.nv, pp.fields(), pOut.cview(),
                                 sph::ParticleRange::all(n), gradP.view());
  double worstGrad = 0;
  for (Index i = 0; i < n; ++i)
    if (v.kind[i] == particles::ParticleKind::fluid)
      worstGrad = std::max(worstGrad, norm(gradP.view()[i] - Vec3d{0, -rho0 * g, 0}));
  EXPECT_LT(worstGrad, 1e-8 * rho0 * g);
}

TEST_F(Hydrostatic, FluidAtRestWithoutBodyForceGivesZero)
{
  sweep({0, 0, 0});
  const auto c = pp.store.cview();
  for (Index i = 0; i < n; ++i) {
    if (c.kind[i] == particles::ParticleKind::wall) {
      ASSERT_EQ(fell.view()[i], 0) << i;
      ASSERT_EQ(pOut.view()[i], 0.0) << i;
    }
  }
}

TEST_F(Hydrostatic, WallValuesDependOnTheFluidOnly)
{
  // Wrong (and wildly varying) wall pressures must not enter (25): one evaluation gives
  // the hydrostatic wall pressure whatever the walls held (FluidSideCorrection.hpp: a
  // coupled one-sweep Jacobi iteration of the boundary values diverged in the cavity).
  auto v = pp.store.view();
  for (Index i = 0; i < n; ++i)
    v.p[i] = v.kind[i] == particles::ParticleKind::fluid ? exact(v.position[i]) : 1e5 * std::sin(7.0 * i);
  double before = 0, after = 0;
  sweep({0, -g, 0});
  for (Index i = 0; i < n; ++i)
    if (v.kind[i] == particles::ParticleKind::wall) {
      before = std::max(before, std::abs(v.p[i] - exact(v.position[i])));
      after = std::max(after, std::abs(pOut.view()[i] - exact(v.position[i])));
    }
  EXPECT_GT(before, 1e4);
  EXPECT_LT(after, 1e-9 * rho0 * g * H) << "wall error after one evaluation " << after;
}

TEST_F(Hydrostatic, WallWithoutFluidSupportKeepsItsPressureAndIsFlagged)
{
  // No fluid weight anywhere (fluid volumes 0): (25) has no denominator; every wall keeps
  // its pressure and is flagged for the fallback count.
  auto v = pp.store.view();
  auto vol = pp.volume.view();
  for (Index i = 0; i < n; ++i) {
    v.p[i] = 123.0 + i;
    if (v.kind[i] == particles::ParticleKind::fluid)
      vol[i] = 0.0;
  }
  sweep({0, -g, 0});
  Index walls = 0;
  for (Index i = 0; i < n; ++i) {
    if (v.kind[i] != particles::ParticleKind::wall)
      continue;
    ++walls;
    ASSERT_EQ(fell.view()[i], 1) << i;
    ASSERT_EQ(pOut.view()[i], 123.0 + i) << i;
  }
  EXPECT_GT(walls, 700);
}

TEST_F(Hydrostatic, ViscousTermFromTheWallTheFluidMeanOrNone)
{
  // Fluid at rest, no body force: (25) reduces to p_i = -nu n.L / den_i, L the viscous
  // source. The walls hold lap u = c n_i (n.L = c from the wall itself), the fluid a constant
  // b (its kernel-weighted mean is b exactly): the fluidMean pressure must be the boundary
  // one scaled by (n_i.b) / c, and none must give 0.
  const double c = 40.0;
  const Vec3d b{1.0, -2.0, 3.0};
  const auto cv = pp.store.cview();
  auto lap = lapU.view();
  for (Index i = 0; i < n; ++i)
    lap[i] = cv.kind[i] == particles::ParticleKind::fluid ? b : c * cv.normal[i];
  std::vector<double> fromWall(static_cast<std::size_t>(n));
  sweep({0, 0, 0}, sph::WallViscousTerm::boundary);
  for (Index i = 0; i < n; ++i)
    fromWall[static_cast<std::size_t>(i)] = pOut.view()[i];
  sweep({0, 0, 0}, sph::WallViscousTerm::fluidMean);
  Index walls = 0;
  for (Index i = 0; i < n; ++i) {
    if (cv.kind[i] != particles::ParticleKind::wall)
      continue;
    ++walls;
    const double w = fromWall[static_cast<std::size_t>(i)];
    ASSERT_LT(w, 0.0) << "wall " << i << ": -nu c / den must be negative";
    EXPECT_NEAR(pOut.view()[i], w * dot(cv.normal[i], b) / c, 1e-9 * std::abs(w)) << "wall " << i;
  }
  EXPECT_GT(walls, 700);
  sweep({0, 0, 0}, sph::WallViscousTerm::none);
  for (Index i = 0; i < n; ++i) {
    if (cv.kind[i] == particles::ParticleKind::wall) {
      ASSERT_EQ(pOut.view()[i], 0.0) << i;
    }
  }
}
