// Issue 7, "no device allocation in the time loop": after its first steps have sized every
// array and workspace, a FluidSolver step allocates nothing in its memory space. Counted
// on the CPU back-end, whose arrays come from the same sizing code as the CUDA ones
// (parallel::DeviceArray, parallel::Workspace; only the allocation call differs), through
// the aligned_alloc interposer of tests/common/HostAllocationCounter.hpp: the cavity on
// the specialised and the general kernels, with and without shifting, with a periodic
// axis, and with the neighbour list in rows instead of slices.
#include "FluidStepTestSupport.hpp"
#include "common/HostAllocationCounter.hpp"
#include "sph/FluidSolver.hpp"

#include <gtest/gtest.h>

using namespace gcsph;

namespace {

struct Scene {
  const char* name;
  bool periodicZ;
  bool specialised;
  double beta;
  sph::NeighbourListLayout layout = sph::NeighbourListLayout::slices;  // the GPU's default
  double skin = 0;  // FluidSolverSettings::neighbourListSkin
};

class FluidStepAllocation : public ::testing::TestWithParam<Scene> {};

TEST_P(FluidStepAllocation, AWarmStepAllocatesNothing)
{
  const Scene sc = GetParam();
  const double delta0 = 0.1;
  const geometry::BoxDomain d = test::cavity({0.6, 0.6, 0.6}, sc.periodicZ);
  sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
  s.beta = sc.beta;
  s.specialisedKernels = sc.specialised;
  s.neighbourListLayout = sc.layout;
  s.neighbourListSkin = sc.skin;
  sph::FluidSolver<double> solver(parallel::Exec::cpu(), s, test::boxStore(d, delta0, 1000));
  ASSERT_EQ(solver.nonPeriodicPath(), sc.specialised && !sc.periodicZ);
  ASSERT_EQ(solver.neighbourListLayout(), sc.layout);
  for (int k = 0; k < 3; ++k)
    solver.step();
  // 30 steps: the noShifting scene's pair count creeps up all along (the particles
  // cluster), which reallocated the CSR list at new maxima before it had headroom.
  std::string allocating;
  const long long builds = solver.neighbourListBuilds();
  for (int k = 4; k <= 33; ++k) {
    const long before = test::hostAllocations();
    solver.step();
    if (const long n = test::hostAllocations() - before)
      allocating += " step " + std::to_string(k) + ": " + std::to_string(n);
  }
  EXPECT_EQ(allocating, "") << "warm steps that allocated";
  if (sc.skin > 0) {  // the kept list's steps and its rebuilds both ran
    EXPECT_GT(solver.neighbourListBuilds(), builds) << "no rebuild in the warm steps";
  }
  ASSERT_FALSE(solver.checkStability().has_value());
  // The counter sees the solver's arrays: building another solver allocates.
  const long beforeBuild = test::hostAllocations();
  sph::FluidSolver<double> other(parallel::Exec::cpu(), s, test::boxStore(d, delta0, 1000));
  other.step();
  EXPECT_GT(test::hostAllocations() - beforeBuild, 10);
}

INSTANTIATE_TEST_SUITE_P(Scenes, FluidStepAllocation,
                         ::testing::Values(Scene{"symmetryZSpecialised", false, true, 0.01},
                                           Scene{"symmetryZGeneral", false, false, 0.01},
                                           Scene{"noShifting", false, true, 0.0},
                                           Scene{"periodicZ", true, true, 0.01},
                                           Scene{"rowsLayout", false, true, 0.0, sph::NeighbourListLayout::rows},
                                           Scene{"listSkin", false, true, 0.01, sph::NeighbourListLayout::slices, 0.01}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
