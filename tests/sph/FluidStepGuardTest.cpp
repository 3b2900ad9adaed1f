// The penetration guard (FluidStepGuard.hpp): a fluid particle closer than the clearance
// to a wall face, or across it, is put back at the clearance with its inward normal
// velocity removed and counted; particles farther in, boundary particles and periodic
// axes are left alone (periodic positions are wrapped, uncounted).
#include "sph/FluidStepGuard.hpp"

#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/ParallelFor.hpp"

#include <gtest/gtest.h>
#include <vector>

using namespace gcsph;
using particles::ParticleKind;

namespace {

struct GuardCase {
  std::vector<ParticleKind> kind;
  std::vector<Vec3d> x, u;
};

// Runs the guard over `c` in the unit box (periodic in z), clearance 0.025, on counts that
// start at `start` (0: the counts of this call alone).
std::vector<std::int32_t> runGuard(GuardCase& c, std::int32_t start = 0)
{
  const Index n = static_cast<Index>(c.kind.size());
  parallel::DeviceArray<ParticleKind> kind(parallel::Backend::cpu, n);
  parallel::DeviceArray<Vec3d> x(parallel::Backend::cpu, n), u(parallel::Backend::cpu, n);
  parallel::DeviceArray<std::int32_t> flag(parallel::Backend::cpu, n);
  for (Index i = 0; i < n; ++i) {
    kind.view()[i] = c.kind[static_cast<std::size_t>(i)];
    x.view()[i] = c.x[static_cast<std::size_t>(i)];
    u.view()[i] = c.u[static_cast<std::size_t>(i)];
    flag.view()[i] = start;
  }
  sph::PeriodicBox<double> box;
  box.lower = {0, 0, 0};
  box.length = {1, 1, 1};
  box.periodic[0] = false;
  box.periodic[1] = false;
  box.periodic[2] = true;
  parallel::parallelFor(parallel::Exec::cpu(), n,
                        sph::FluidStepGuard<double>{kind.cview(), box, 0.025, x.view(), u.view(), flag.view()});
  std::vector<std::int32_t> flags(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    c.x[static_cast<std::size_t>(i)] = x.view()[i];
    c.u[static_cast<std::size_t>(i)] = u.view()[i];
    flags[static_cast<std::size_t>(i)] = flag.view()[i];
  }
  return flags;
}

} // namespace

TEST(FluidStepGuard, PutsParticlesBackAtTheClearanceAndCountsThem)
{
  GuardCase c;
  c.kind = {ParticleKind::fluid, ParticleKind::fluid, ParticleKind::fluid,
            ParticleKind::fluid, ParticleKind::fluid, ParticleKind::wall};
  c.x = {{0.01, 0.5, 0.5},    // 0: inside the clearance of xMin, moving in
         {-0.2, 0.5, 0.5},    // 1: across xMin
         {0.5, 0.99, 0.5},    // 2: inside the clearance of yMax, moving out of it
         {0.001, 0.999, 0.5}, // 3: the corner xMin/yMax, both faces act
         {0.5, 0.5, 0.5},     // 4: interior
         {0.0, 0.5, 0.5}};    // 5: a wall particle on xMin
  c.u = {{-1, 0.3, 0}, {-2, 0, 0}, {0, -0.5, 0}, {-1, 1, 0.2}, {-1, -1, -1}, {0, 0, 0}};
  const auto flags = runGuard(c);
  EXPECT_EQ(flags, (std::vector<std::int32_t>{1, 1, 1, 2, 0, 0}));
  EXPECT_DOUBLE_EQ(c.x[0].x, 0.025);
  EXPECT_EQ(c.u[0], (Vec3d{0, 0.3, 0})); // inward normal component removed, tangential kept
  EXPECT_DOUBLE_EQ(c.x[1].x, 0.025);
  EXPECT_EQ(c.u[1], (Vec3d{0, 0, 0}));
  EXPECT_DOUBLE_EQ(c.x[2].y, 0.975);
  EXPECT_EQ(c.u[2], (Vec3d{0, -0.5, 0})); // already moving away from yMax: kept
  EXPECT_DOUBLE_EQ(c.x[3].x, 0.025);
  EXPECT_DOUBLE_EQ(c.x[3].y, 0.975);
  EXPECT_EQ(c.u[3], (Vec3d{0, 0, 0.2}));
  EXPECT_EQ(c.x[4], (Vec3d{0.5, 0.5, 0.5}));
  EXPECT_EQ(c.u[4], (Vec3d{-1, -1, -1}));
  EXPECT_EQ(c.x[5], (Vec3d{0.0, 0.5, 0.5})); // boundary particles are never moved
}

TEST(FluidStepGuard, AddsToTheRunningCounts)
{
  // The counts are running totals per slot (the solver sums them at its diagnostics): an
  // intervention adds the faces that acted, no intervention adds nothing.
  GuardCase c;
  c.kind = {ParticleKind::fluid, ParticleKind::fluid, ParticleKind::fluid, ParticleKind::wall};
  c.x = {{0.01, 0.5, 0.5}, {0.001, 0.999, 0.5}, {0.5, 0.5, 0.5}, {0.0, 0.5, 0.5}};
  c.u = {{-1, 0, 0}, {-1, 1, 0}, {0, 0, 0}, {0, 0, 0}};
  EXPECT_EQ(runGuard(c, 5), (std::vector<std::int32_t>{6, 7, 5, 5}));
}

TEST(FluidStepGuard, WrapsPeriodicAxesWithoutCounting)
{
  GuardCase c;
  c.kind = {ParticleKind::fluid, ParticleKind::fluid};
  c.x = {{0.5, 0.5, 1.01}, {0.5, 0.5, -0.005}}; // z periodic: no clearance there
  c.u = {{0, 0, 1}, {0, 0, -1}};
  const auto flags = runGuard(c);
  EXPECT_EQ(flags, (std::vector<std::int32_t>{0, 0}));
  EXPECT_NEAR(c.x[0].z, 0.01, 1e-12);
  EXPECT_NEAR(c.x[1].z, 0.995, 1e-12);
  EXPECT_EQ(c.u[0], (Vec3d{0, 0, 1}));
  EXPECT_EQ(c.u[1], (Vec3d{0, 0, -1}));
}
