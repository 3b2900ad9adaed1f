// Issue 7, "no device allocation in the time loop", with bodies: after its first steps a
// CoupledSolver step (fluid stages, the loads' per-body sums, the surface kinematics, the
// guard at the bodies) allocates no array in its memory space. Counted on the CPU back-end
// through the aligned_alloc interposer of tests/common/HostAllocationCounter.hpp
// (parallel::DeviceArray and Workspace allocate there; the CUDA back-end sizes the same
// arrays by the same code). Contact (DEM) is host code on host containers, not counted.
#include "CoupledCaseSupport.hpp"
#include "common/HostAllocationCounter.hpp"
#include "solids/CoupledSolver.hpp"

#include <gtest/gtest.h>

using namespace gcsph;

namespace {

TEST(CoupledStepAllocation, AWarmStepWithASinkingSphereAllocatesNothing)
{
  test::SphereInBox o;
  o.density = 3000;
  const test::CoupledCase c = test::buildSphereInBox(o);
  solids::CoupledSolver<double> solver(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0);
  double t = 0;
  for (int k = 0; k < 3; ++k, t += c.settings.dt)
    solver.step(t);
  const long before = test::hostAllocations();
  for (int k = 0; k < 10; ++k, t += c.settings.dt)
    solver.step(t);
  EXPECT_EQ(test::hostAllocations() - before, 0) << "allocations in 10 warm steps";
  ASSERT_FALSE(solver.checkStability().has_value());
  EXPECT_LT(solver.bodies()[0].state.velocity.y(), 0.0) << "the sphere sinks";
  // The counter sees the solver's arrays: building another solver allocates.
  const long beforeBuild = test::hostAllocations();
  solids::CoupledSolver<double> other(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0);
  other.step(0.0);
  EXPECT_GT(test::hostAllocations() - beforeBuild, 10);
}

}  // namespace
