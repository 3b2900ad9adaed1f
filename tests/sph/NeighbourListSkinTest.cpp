// The neighbour list kept over steps with a skin (FluidSolverSettings::neighbourListSkin,
// issue 7), on every back-end: at every step, kept or rebuilt, the list gives each
// particle exactly its neighbours within R at the current positions (against brute force);
// it is rebuilt only now and then; the run agrees with the list of every step to
// round-off without shifting, and to ~1e-6 with it (shifting, after the positions moved,
// sees the pairs within R there; a list of every step has those of the step's start); and a run split in two at a renewNeighbours() (a write) equals one run bit for
// bit. A kernel source: the neighbours are counted by a kernel on the back-end.
#include "FluidStepTestSupport.hpp"
#include "common/Backends.hpp"
#include "parallel/Macros.hpp"
#include "parallel/ParallelFor.hpp"
#include "sph/FluidSolver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <vector>

using namespace gcsph;

namespace {

class NeighbourListSkin : public ::testing::TestWithParam<parallel::Backend> {
protected:
  void SetUp() override { GCSPH_SKIP_IF_UNAVAILABLE(GetParam()); }
  parallel::Exec exec() const { return parallel::Exec{GetParam()}; }
};

// The solver tests' cavity (FluidStepTestSupport.hpp), coarse, with a list skin.
sph::FluidSolverSettings cavity(geometry::BoxDomain& d, double delta0, double skin)
{
  d = test::cavity({0.6, 0.6, 0.6});
  sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
  s.neighbourListSkin = skin;
  return s;
}

// Per particle: the neighbours the view gives, and those of them nearer than `inner`.
template <class NV>
struct CountNeighbours {
  NV nv;
  double inner2;
  parallel::Span<Index> total, near;
  GCSPH_HD void operator()(Index i) const
  {
    Index t = 0, c = 0;
    nv.forEachNeighbour(i, [&](Index, const Vec3<double>&, double r2) {
      ++t;
      if (r2 < inner2) ++c;
    });
    total[i] = t;
    near[i] = c;
  }
};

// Checks the solver's list of this step against brute force at the current positions:
// the pairs nearer than R (1 - 1e-6) all there, none beyond R (1 + 1e-6) (a margin for
// the rounding of r^2 on either side, FMA on the device).
void expectExactNeighbours(const parallel::Exec& exec, const sph::FluidSolver<double>& solver, double R, int step)
{
  const Index n = solver.store().size();
  parallel::DeviceArray<Index> total(exec.backend, n), near(exec.backend, n);
  const double inner = R * (1 - 1e-6), outer = R * (1 + 1e-6);
  parallel::parallelFor(exec, n,
                        CountNeighbours<sph::CsrNeighbourView<double>>{solver.neighbours(), inner * inner,
                                                                       total.view(), near.view()});
  const std::vector<Index> t = total.toHost(), c = near.toHost();
  const test::Store h(solver.store(), parallel::Backend::cpu);
  const auto x = h.cview().position;
  int bad = 0;
  for (Index i = 0; i < n && bad < 5; ++i) {
    Index certain = 0, possible = 0;
    for (Index j = 0; j < n; ++j) {
      if (j == i) continue;
      const double r2 = norm2(x[i] - x[j]);
      certain += r2 < inner * inner ? 1 : 0;
      possible += r2 < outer * outer ? 1 : 0;
    }
    const auto k = static_cast<std::size_t>(i);
    if (c[k] != certain || t[k] < certain || t[k] > possible) {
      ADD_FAILURE() << "step " << step << ", particle " << i << ": the list gives " << t[k] << " neighbours ("
                    << c[k] << " nearer than R (1 - 1e-6)), brute force " << certain << " to " << possible;
      ++bad;
    }
  }
}

// One step through the phases, the list checked after it is built (or kept).
void stepChecked(const parallel::Exec& exec, sph::FluidSolver<double>& solver, double R, int step)
{
  solver.sortParticles();
  solver.buildNeighbours();
  expectExactNeighbours(exec, solver, R, step);
  test::stepFromRates(solver);
}

TEST_P(NeighbourListSkin, KeptOrRebuiltTheListHoldsExactlyTheNeighboursWithinR)
{
  const double delta0 = 0.1, skin = 0.02;
  geometry::BoxDomain d;
  const sph::FluidSolverSettings s = cavity(d, delta0, skin);
  // Fluid positions jittered by up to 0.2 delta0 (a fixed sequence): pair distances spread
  // over R, so that a list kept too long would miss pairs coming within R.
  test::Store start = test::boxStore(d, delta0, 1000);
  auto v = start.view();
  std::uint32_t seed = 12345;
  const auto jitter = [&seed, delta0] {
    seed = seed * 1664525u + 1013904223u;
    return 0.2 * delta0 * (static_cast<double>(seed >> 8) / 16777216.0 - 0.5) * 2;
  };
  for (Index i = 0; i < start.size(); ++i)
    if (v.kind[i] == particles::ParticleKind::fluid)
      for (int a = 0; a < 3; ++a) v.position[i][a] += jitter();
  sph::FluidSolver<double> solver(exec(), s, start);
  const int steps = 60;
  for (int k = 1; k <= steps; ++k)
    stepChecked(exec(), solver, s.support * delta0, k);
  // The fluid starts from rest under the lid: the list outlives several steps, not all.
  EXPECT_GT(solver.neighbourListBuilds(), 1) << "a particle moved half the skin: the list must have been rebuilt";
  EXPECT_LT(solver.neighbourListBuilds(), steps / 2) << "the list was not kept";
  std::printf("skin %.2g delta0: %lld list builds in %d steps\n", skin, solver.neighbourListBuilds(), steps);
}

// Matches each particle of a with the particle of b at the same place (the runs' orders
// differ) and returns the largest velocity and pressure differences.
void expectSameRun(const test::Store& one, const test::Store& other, double tolX, double tolU, double tolP)
{
  const test::Store a(one, parallel::Backend::cpu), b(other, parallel::Backend::cpu);
  ASSERT_EQ(a.size(), b.size());
  const auto ca = a.cview(), cb = b.cview();
  double du = 0, dp = 0, dx = 0, umax = 0;
  for (Index i = 0; i < a.size(); ++i) {
    Index best = -1;
    double bestD = 1e300;
    for (Index j = 0; j < b.size(); ++j) {
      const double r = norm2(ca.position[i] - cb.position[j]);
      if (r < bestD && ca.kind[i] == cb.kind[j]) bestD = r, best = j;
    }
    ASSERT_GE(best, 0);
    dx = std::max(dx, std::sqrt(bestD));
    du = std::max(du, norm(ca.velocity[i] - cb.velocity[best]));
    dp = std::max(dp, std::abs(ca.p[i] - cb.p[best]));
    umax = std::max(umax, norm(ca.velocity[i]));
  }
  std::printf("kept list against a list every step: |dx| %.3g m, |du| %.3g m/s, |dp| %.3g Pa (max |u| %.3g)\n", dx,
              du, dp, umax);
  EXPECT_GT(umax, 0.02) << "the lid must have set the fluid moving";
  EXPECT_LT(dx, tolX);
  EXPECT_LT(du, tolU);
  EXPECT_LT(dp, tolP);
}

TEST_P(NeighbourListSkin, TheRunAgreesWithAListBuiltEveryStep)
{
  const double delta0 = 0.1;
  for (const double beta : {0.0, 0.01}) {
    geometry::BoxDomain d;
    sph::FluidSolverSettings kept = cavity(d, delta0, 0.02);
    sph::FluidSolverSettings every = cavity(d, delta0, 0.0);
    kept.beta = every.beta = beta;
    const test::Store start = test::boxStore(d, delta0, 1000);
    sph::FluidSolver<double> a(exec(), kept, start), b(exec(), every, start);
    for (int k = 0; k < 60; ++k) {
      a.step();
      b.step();
    }
    EXPECT_GT(a.neighbourListBuilds(), 1);
    EXPECT_LT(a.neighbourListBuilds(), 30);
    EXPECT_EQ(b.neighbourListBuilds(), 60);
    std::printf("beta %g: ", beta);
    if (beta == 0)
      expectSameRun(a.store(), b.store(), 1e-12, 1e-12, 1e-8);  // the same sums in another order
    else
      expectSameRun(a.store(), b.store(), 1e-4 * delta0, 1e-5, 1e-2);  // measured 1.7e-6 m, 3.3e-6 m/s, 5.7e-3 Pa
  }
}

TEST_P(NeighbourListSkin, ASplitRunRenewedAtTheSplitEqualsOneRunBitwise)
{
  // What gcsphSolve does: renewNeighbours() at a write; the restart's first step sorts.
  const double delta0 = 0.1;
  geometry::BoxDomain d;
  const sph::FluidSolverSettings s = cavity(d, delta0, 0.2);
  const test::Store start = test::boxStore(d, delta0, 1000);
  sph::FluidSolver<double> one(exec(), s, start);
  for (int k = 0; k < 20; ++k) {
    if (k == 10) one.renewNeighbours();
    one.step();
  }
  sph::FluidSolver<double> first(exec(), s, start);
  for (int k = 0; k < 10; ++k)
    first.step();
  const test::Store half(first.store(), parallel::Backend::cpu);
  sph::FluidSolver<double> second(exec(), s, half);
  for (int k = 0; k < 10; ++k)
    second.step();
  const test::Store x(one.store(), parallel::Backend::cpu), y(second.store(), parallel::Backend::cpu);
  ASSERT_EQ(x.size(), y.size());
  const auto same = [&](const auto& p, const auto& q) {
    return std::memcmp(p.data(), q.data(), static_cast<std::size_t>(x.size()) * sizeof(p[0])) == 0;
  };
  EXPECT_TRUE(same(x.cview().position, y.cview().position));
  EXPECT_TRUE(same(x.cview().velocity, y.cview().velocity));
  EXPECT_TRUE(same(x.cview().rho, y.cview().rho));
  EXPECT_TRUE(same(x.cview().p, y.cview().p));
}

INSTANTIATE_TEST_SUITE_P(Backends, NeighbourListSkin, ::testing::ValuesIn(test::allBackends()),
                         test::backendParamName);

} // namespace
