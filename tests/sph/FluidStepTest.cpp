// Whole steps of FluidSolver on every back-end (CUDA cases skip without a device):
// a fluid at rest stays at rest; the diagnostics' mean density is the fluid's mass over its
// volume; a hydrostatic box under a body force stays (nearly) at
// rest; the cavity at delta0 = 0.05 (20 x 20 x 2) runs 200 steps stably and the lid
// drives a flow of the right sign; a run split in two equals one run bit for bit; the
// velocity derivatives inside the correction pass give the run of their own pass to
// round-off; B and Bhat once per step move the run by under 1 % of its time-step error; the
// kernels specialised on a box without periodic axes give the general
// path's run bit for bit, and so do the two layouts of the neighbour list; a boundary pressure past the tensile limit of (4) stops the run naming that
// particle; a symmetry particle in the covered mask keeps its values, which enter the sums;
// the wall sites' images beyond the symmetry faces (geometry/WallImages.hpp) carry their
// partners' p, rho and (reflected) a through the steps, and an image without a partner stops the solver
// at its first list, naming it.
#include "FluidStepTestSupport.hpp"
#include "common/Backends.hpp"
#include "core/Error.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/FluidSolver.hpp"
#include "sph/TimeStepControl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>
#include <optional>
#include <string>
#include <vector>

using namespace gcsph;

namespace {

class FluidStep : public ::testing::TestWithParam<parallel::Backend> {
protected:
  void SetUp() override { GCSPH_SKIP_IF_UNAVAILABLE(GetParam()); }
  parallel::Exec exec() const { return parallel::Exec{GetParam()}; }
};

double maxFluidSpeed(const test::Store& s)
{
  const test::Store h(s, parallel::Backend::cpu);
  const auto c = h.cview();
  double m = 0;
  for (Index i = 0; i < h.size(); ++i)
    if (c.kind[i] == particles::ParticleKind::fluid)
      m = std::max(m, norm(c.velocity[i]));
  return m;
}


// Two runs' particles equal bit for bit (positions, velocities, densities, pressures), and
// the lid set the fluid moving.
void expectSameStateBitwise(const test::Store& one, const test::Store& other)
{
  const test::Store a(one, parallel::Backend::cpu), b(other, parallel::Backend::cpu);
  ASSERT_EQ(a.size(), b.size());
  const auto ca = a.cview(), cb = b.cview();
  const auto same = [](const auto& x, const auto& y, Index n) {
    return std::memcmp(x.data(), y.data(), n * sizeof(x[0])) == 0;
  };
  EXPECT_TRUE(same(ca.position, cb.position, a.size()));
  EXPECT_TRUE(same(ca.velocity, cb.velocity, a.size()));
  EXPECT_TRUE(same(ca.rho, cb.rho, a.size()));
  EXPECT_TRUE(same(ca.p, cb.p, a.size()));
  EXPECT_GT(maxFluidSpeed(a), 0.02) << "the lid must have set the fluid moving";
}

} // namespace

TEST_P(FluidStep, FluidAtRestStaysAtRest)
{
  const geometry::BoxDomain d = test::boxDomain({0, 0, 0}, {0.6, 0.6, 0.6}, geometry::FaceCondition::noSlip);
  sph::FluidSolverSettings s = test::solverSettings(d, 0.1);
  s.nu = 0.01;
  s.dt = sph::timeStep({0.1, s.cs, s.nu, 0.1, 1.0});
  sph::FluidSolver<double> solver(exec(), s, test::boxStore(d, 0.1, s.rho0));
  for (int k = 0; k < 50; ++k)
    solver.step();
  EXPECT_FALSE(solver.checkStability().has_value());
  EXPECT_LT(maxFluidSpeed(solver.store()), 1e-10);
  const auto diag = solver.diagnostics();
  EXPECT_EQ(diag.guardInterventions, 0);
  EXPECT_NEAR(diag.minDensityRatio, 1.0, 1e-12);
  EXPECT_NEAR(diag.maxDensityRatio, 1.0, 1e-12);
  EXPECT_NEAR(diag.meanDensityRatio, 1.0, 1e-12);
  EXPECT_EQ(solver.fluidCount(), 216);
}

TEST_P(FluidStep, MeanDensityIsTheFluidsMassOverItsVolume)
{
  // Half the fluid at 0.9 rho0, half at 1.2 rho0, the walls at 3 rho0: the mean of the
  // diagnostics is sum m / (rho0 sum m / rho) over the fluid alone, 1 / ((1/0.9 + 1/1.2) / 2)
  // = 1.0286, not the arithmetic 1.05, and the walls' density does not enter.
  const geometry::BoxDomain d = test::boxDomain({0, 0, 0}, {0.6, 0.6, 0.6}, geometry::FaceCondition::noSlip);
  sph::FluidSolverSettings s = test::solverSettings(d, 0.1);
  s.dt = sph::timeStep({0.1, s.cs, s.nu, 0.1, 1.0});
  test::Store store = test::boxStore(d, 0.1, s.rho0);
  auto v = store.view();
  Index fluid = 0;
  for (Index i = 0; i < store.size(); ++i)
    v.rho[i] = v.kind[i] == particles::ParticleKind::fluid ? s.rho0 * (fluid++ % 2 == 0 ? 0.9 : 1.2) : 3 * s.rho0;
  ASSERT_EQ(fluid % 2, 0);
  sph::FluidSolver<double> solver(exec(), s, store);
  const auto diag = solver.diagnostics();
  EXPECT_NEAR(diag.meanDensityRatio, 2.0 / (1 / 0.9 + 1 / 1.2), 1e-12);
  EXPECT_NEAR(diag.minDensityRatio, 0.9, 1e-12);
  EXPECT_NEAR(diag.maxDensityRatio, 1.2, 1e-12);
}

TEST_P(FluidStep, HydrostaticBoxStaysNearlyAtRest)
{
  // Closed box, body force g on the fluid, hydrostatic initial state. The walls' (25)
  // must hold the fluid: speeds stay far below sqrt(g H) (the free-fall scale).
  const double g = 1.0, H = 0.6, delta0 = 0.1;
  const geometry::BoxDomain d = test::boxDomain({0, 0, 0}, {0.6, H, 0.6}, geometry::FaceCondition::noSlip);
  sph::FluidSolverSettings s = test::solverSettings(d, delta0);
  s.nu = 0.01;
  s.gFluid = Vec3d{0, -g, 0};
  s.dt = sph::timeStep({delta0, s.cs, s.nu, 0.1, 1.0});
  test::Store store = test::boxStore(d, delta0, s.rho0);
  const sph::EquationOfState<double> eos{s.rho0, s.cs, s.gamma};
  auto v = store.view();
  for (Index i = 0; i < store.size(); ++i) {
    v.p[i] = s.rho0 * g * (H - v.position[i].y);
    v.rho[i] = eos.density(v.p[i]);
  }
  sph::FluidSolver<double> solver(exec(), s, store);
  for (int k = 0; k < 50; ++k)
    solver.step();
  EXPECT_FALSE(solver.checkStability().has_value());
  const double umax = maxFluidSpeed(solver.store());
  EXPECT_LT(umax, 1e-3 * std::sqrt(g * H)) << "max |u| after 50 steps";
  // And the fluid keeps its hydrostatic pressure, to 2% of rho0 g H.
  const test::Store h(solver.store(), parallel::Backend::cpu);
  const auto c = h.cview();
  for (Index i = 0; i < h.size(); ++i)
    if (c.kind[i] == particles::ParticleKind::fluid) {
      EXPECT_NEAR(c.p[i], s.rho0 * g * (H - c.position[i].y), 0.02 * s.rho0 * g * H) << "fluid particle " << i;
    }
  EXPECT_EQ(solver.diagnostics().guardInterventions, 0);
}

TEST_P(FluidStep, DiagnosticsCountTheFallbacksOfTheLastEvaluation)
{
  // Thresholds no B or Bhat can meet (lambda_min > 2 x the mean eigenvalue): every
  // particle's correction falls back, and the boundary values' fluid-side B too. The
  // solver counts the flags when the diagnostics ask (not at every stage).
  const double delta0 = 0.1;
  const geometry::BoxDomain d = test::cavity({0.6, 0.6, 0.6});
  sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
  const test::Store start = test::boxStore(d, delta0, 1000);
  sph::FluidSolver<double> fine(exec(), s, start);
  s.correction.minEigenRatioB = 2;
  s.correction.minPivotRatioBhat = 2;
  sph::FluidSolver<double> all(exec(), s, start);
  const auto before = all.diagnostics();
  EXPECT_EQ(before.fallbacksB + before.fallbacksBhat + before.boundaryFallbacks, 0) << "nothing evaluated yet";
  fine.step();
  all.step();
  const auto f = fine.diagnostics(), a = all.diagnostics();
  EXPECT_EQ(f.fallbacksB, 0);
  EXPECT_EQ(f.fallbacksBhat, 0);
  EXPECT_EQ(f.boundaryFallbacks, 0);
  EXPECT_EQ(a.fallbacksB, all.store().size()) << "every particle's B fell back";
  EXPECT_GT(a.fallbacksBhat, 0);
  EXPECT_GT(a.boundaryFallbacks, 0);
  EXPECT_LE(a.boundaryFallbacks, all.store().size() - all.fluidCount());
}

TEST_P(FluidStep, DiagnosticsCountEveryGuardInterventionSinceTheStart)
{
  // One fluid particle put inside the guard's clearance (delta0/4) of the x = 0 wall, moving
  // into it: the guard acts on it in the first step, and the count is the run's total.
  const double delta0 = 0.1;
  const geometry::BoxDomain d = test::cavity({0.6, 0.6, 0.6});
  test::Store start = test::boxStore(d, delta0, 1000);
  auto v = start.view();
  Index nearest = -1;
  for (Index i = 0; i < start.size(); ++i)
    if (v.kind[i] == particles::ParticleKind::fluid && (nearest < 0 || v.position[i].x < v.position[nearest].x))
      nearest = i;
  v.position[nearest].x = 0.2 * delta0;
  v.velocity[nearest] = Vec3d{-0.01, 0, 0};
  sph::FluidSolver<double> solver(exec(), test::cavitySettings(d, delta0), start);
  EXPECT_EQ(solver.diagnostics().guardInterventions, 0);
  solver.step();
  const long long first = solver.diagnostics().guardInterventions;
  EXPECT_GE(first, 1) << "the guard put the particle back";
  for (int k = 0; k < 3; ++k)
    solver.step();
  EXPECT_GE(solver.diagnostics().guardInterventions, first) << "a running count";
}

TEST_P(FluidStep, CavityRunsStablyAndTheLidDrivesTheFlow)
{
  const double delta0 = 0.05;
  const geometry::BoxDomain d = test::cavity({1, 1, 0.1});
  sph::FluidSolver<double> solver(exec(), test::cavitySettings(d, delta0), test::boxStore(d, delta0, 1000));
  ASSERT_EQ(solver.fluidCount(), 800);
  for (int k = 0; k < 200; ++k) {
    solver.step();
    const auto bad = solver.checkStability();
    ASSERT_FALSE(bad.has_value()) << "step " << k + 1 << ": " << bad->reason << " at particle " << bad->particle;
  }
  const auto diag = solver.diagnostics();
  EXPECT_GT(diag.kineticEnergy, 0.1);
  EXPECT_LT(diag.maxSpeed, 1.0);
  EXPECT_GT(diag.minDensityRatio, 0.95);
  EXPECT_LT(diag.maxDensityRatio, 1.05);
  EXPECT_EQ(diag.fallbacksB, 0);
  // The centreline x = 0.5: u_x > 0 under the lid, u_x < 0 near the bottom (return flow).
  const test::Store h(solver.store(), parallel::Backend::cpu);
  const auto c = h.cview();
  double top = 0, bottom = 0;
  int nTop = 0, nBottom = 0;
  for (Index i = 0; i < h.size(); ++i) {
    if (c.kind[i] != particles::ParticleKind::fluid || std::abs(c.position[i].x - 0.5) > 0.05)
      continue;
    if (c.position[i].y > 0.95)
      top += c.velocity[i].x, ++nTop;
    if (c.position[i].y < 0.3)
      bottom += c.velocity[i].x, ++nBottom;
  }
  ASSERT_GT(nTop, 0);
  ASSERT_GT(nBottom, 0);
  EXPECT_GT(top / nTop, 0.2);
  EXPECT_LT(bottom / nBottom, 0.0);
}

TEST_P(FluidStep, SplitRunEqualsOneRunBitwise)
{
  const double delta0 = 0.1;
  const geometry::BoxDomain d = test::cavity({0.6, 0.6, 0.6});
  const sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
  const test::Store start = test::boxStore(d, delta0, 1000);
  sph::FluidSolver<double> one(exec(), s, start);
  for (int k = 0; k < 20; ++k)
    one.step();
  sph::FluidSolver<double> first(exec(), s, start);
  for (int k = 0; k < 10; ++k)
    first.step();
  const test::Store half(first.store(), parallel::Backend::cpu); // what a restart reads back
  sph::FluidSolver<double> second(exec(), s, half);
  for (int k = 0; k < 10; ++k)
    second.step();
  expectSameStateBitwise(one.store(), second.store());
}

TEST_P(FluidStep, VelocityDerivativesInTheCorrectionPassGiveTheSameRun)
{
  // sphSchemes velocityDerivatives: grad^c u and lap^c u in their own pass or inside the
  // correction pass (FluidSolverSettings.hpp) are the same operators summed in another
  // order: 20 steps of the cavity agree to round-off (double), and the run moved.
  const double delta0 = 0.1;
  const geometry::BoxDomain d = test::cavity({0.6, 0.6, 0.6});
  sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
  const test::Store start = test::boxStore(d, delta0, 1000);
  sph::FluidSolver<double> own(exec(), s, start);
  s.velocityInCorrectionPass = true;
  sph::FluidSolver<double> inCorrection(exec(), s, start);
  for (int k = 0; k < 20; ++k) {
    own.step();
    inCorrection.step();
  }
  const test::Store a(own.store(), parallel::Backend::cpu), b(inCorrection.store(), parallel::Backend::cpu);
  ASSERT_EQ(a.size(), b.size());
  const auto ca = a.cview(), cb = b.cview();
  double dx = 0, du = 0, dp = 0, pScale = 1;
  for (Index i = 0; i < a.size(); ++i) {
    dx = std::max(dx, norm(ca.position[i] - cb.position[i]));
    du = std::max(du, norm(ca.velocity[i] - cb.velocity[i]));
    dp = std::max(dp, std::abs(ca.p[i] - cb.p[i]));
    pScale = std::max(pScale, std::abs(ca.p[i]));
  }
  EXPECT_LT(dx, 1e-12 * delta0);
  EXPECT_LT(du, 1e-10) << "lid speed 1";
  EXPECT_LT(dp, 1e-10 * pScale);
  EXPECT_GT(maxFluidSpeed(a), 0.02) << "the lid must have set the fluid moving";
}

// B, Bhat and V once per step (FluidSolverSettings::correctionsPerStep) against at every
// stage: the second stage reuses the first's, so a step runs one correction pass instead of
// two (the profile's counts), and the run differs from the per-stage run by less than the
// per-stage run's own time-step error (the same run with dt / 2 to the same time), yet
// differs (the path is not the per-stage one): by less than a hundredth of it.
TEST_P(FluidStep, CorrectionsOncePerStepChangeTheRunByLessThanTheTimeStepError)
{
  const double delta0 = 0.1;
  const geometry::BoxDomain d = test::cavity({0.6, 0.6, 0.6});
  sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
  s.profile = true;
  const test::Store start = test::boxStore(d, delta0, 1000);
  const int steps = 40;
  sph::FluidSolver<double> perStage(exec(), s, start);
  sph::FluidSolverSettings half = s;
  half.dt = s.dt / 2;
  sph::FluidSolver<double> finer(exec(), half, start);
  s.correctionsPerStep = true;
  sph::FluidSolver<double> perStep(exec(), s, start);
  for (int k = 0; k < steps; ++k) {
    perStage.step();
    perStep.step();
    finer.step();
    finer.step();
  }
  const auto count = [](sph::FluidSolver<double>& solver, const std::string& name) {
    long long c = 0;
    for (const auto& stage : solver.profile())
      if (stage.name == name)
        c += stage.count;
    return c;
  };
  EXPECT_EQ(count(perStage, "correction B, Bhat (10)-(11)"), 2 * steps);
  EXPECT_EQ(count(perStep, "correction B, Bhat (10)-(11)"), steps);
  EXPECT_EQ(count(perStep, "grad u + lap u (12), (13)"), 2 * steps) << "grad u, lap u at both stages";
  const test::Store a(perStage.store(), parallel::Backend::cpu), b(perStep.store(), parallel::Backend::cpu),
      f(finer.store(), parallel::Backend::cpu);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), f.size());
  const auto ca = a.cview(), cb = b.cview(), cf = f.cview();
  // The stores' orders depend on the history of the sorts: pair each particle with the
  // nearest one of the same kind in the other run (they move apart by far less than delta0).
  const auto nearest = [&](const auto& other, Index i) {
    Index best = -1;
    for (Index j = 0; j < a.size(); ++j)
      if (other.kind[j] == ca.kind[i] &&
          (best < 0 || norm(other.position[j] - ca.position[i]) < norm(other.position[best] - ca.position[i])))
        best = j;
    return best;
  };
  double duStep = 0, duTime = 0, dpStep = 0, dpTime = 0, dx = 0;
  for (Index i = 0; i < a.size(); ++i) {
    const Index j = nearest(cb, i), k = nearest(cf, i);
    dx = std::max({dx, norm(ca.position[i] - cb.position[j]), norm(ca.position[i] - cf.position[k])});
    duStep = std::max(duStep, norm(ca.velocity[i] - cb.velocity[j]));
    duTime = std::max(duTime, norm(ca.velocity[i] - cf.velocity[k]));
    dpStep = std::max(dpStep, std::abs(ca.p[i] - cb.p[j]));
    dpTime = std::max(dpTime, std::abs(ca.p[i] - cf.p[k]));
  }
  std::printf("per step against per stage: |du| %.3e |dp| %.3e; dt/2 against dt: |du| %.3e |dp| %.3e\n", duStep, dpStep,
              duTime, dpTime);
  ASSERT_LT(dx, 0.05 * delta0) << "the pairs are the same particles";
  EXPECT_GT(duStep, 0.0) << "the per-step path is another path";
  // Seen (CPU, double): |du| 2.6e-6 against 9.3e-3, |dp| 0.013 Pa against 89 Pa.
  EXPECT_LT(duStep, 0.01 * duTime);
  EXPECT_LT(dpStep, 0.01 * dpTime);
  EXPECT_GT(maxFluidSpeed(a), 0.02) << "the lid must have set the fluid moving";
}

// The kernels specialised on the scene (FluidSolverSettings::specialisedKernels): the cavity
// between symmetry planes has no periodic axis, so its step goes without the minimum image;
// 20 steps equal the general path's bit for bit, and the run moved. A periodic box, or the
// setting off, takes the general path.
TEST_P(FluidStep, SpecialisedKernelsGiveTheGeneralPathsRunBitwise)
{
  const parallel::Exec exec = this->exec();
  const double delta0 = 0.1;
  const geometry::BoxDomain d = test::cavity({0.6, 0.6, 0.6});
  sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
  const test::Store start = test::boxStore(d, delta0, 1000);
  sph::FluidSolver<double> specialised(exec, s, start);
  s.specialisedKernels = false;
  sph::FluidSolver<double> general(exec, s, start);
  ASSERT_TRUE(specialised.nonPeriodicPath());
  ASSERT_FALSE(general.nonPeriodicPath());
  for (int k = 0; k < 20; ++k) {
    specialised.step();
    general.step();
  }
  expectSameStateBitwise(specialised.store(), general.store());

  const geometry::BoxDomain periodic = test::cavity({0.6, 0.6, 0.6}, /*periodicZ=*/true);
  sph::FluidSolverSettings ps = test::cavitySettings(periodic, delta0);
  const test::Store pstart = test::boxStore(periodic, delta0, 1000);
  EXPECT_FALSE(sph::FluidSolver<double>(exec, ps, pstart).nonPeriodicPath()) << "a periodic axis needs the minimum image";
}

TEST_P(FluidStep, TheNeighbourListsLayoutsGiveTheSameRunBitwise)
{
  const parallel::Exec exec = this->exec();
  const double delta0 = 0.1;
  for (const bool periodicZ : {false, true}) {
    SCOPED_TRACE(periodicZ ? "periodic z" : "symmetry z");
    const geometry::BoxDomain d = test::cavity({0.6, 0.6, 0.6}, periodicZ);
    sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
    const test::Store start = test::boxStore(d, delta0, 1000);
    s.neighbourListLayout = sph::NeighbourListLayout::slices;
    sph::FluidSolver<double> slices(exec, s, start);
    s.neighbourListLayout = sph::NeighbourListLayout::rows;
    sph::FluidSolver<double> rows(exec, s, start);
    ASSERT_EQ(slices.neighbourListLayout(), sph::NeighbourListLayout::slices);
    ASSERT_EQ(rows.neighbourListLayout(), sph::NeighbourListLayout::rows);
    for (int k = 0; k < 20; ++k) {
      slices.step();
      rows.step();
    }
    expectSameStateBitwise(slices.store(), rows.store());
  }
}

TEST_P(FluidStep, BoundaryPastTheCavitationLimitIsNamed)
{
  const geometry::BoxDomain d = test::boxDomain({0, 0, 0}, {0.6, 0.6, 0.6}, geometry::FaceCondition::noSlip);
  sph::FluidSolverSettings s = test::solverSettings(d, 0.1);
  s.dt = 1e-3;
  test::Store store = test::boxStore(d, 0.1, s.rho0);
  auto v = store.view();
  Index wall = -1;
  for (Index i = 0; i < store.size() && wall < 0; ++i)
    if (v.kind[i] == particles::ParticleKind::wall)
      wall = i;
  ASSERT_GE(wall, 0);
  const double pMin = -s.rho0 * s.cs * s.cs / s.gamma;
  v.p[wall] = 1.01 * pMin;
  const Vec3d x = v.position[wall];
  {
    sph::FluidSolver<double> solver(exec(), s, store);
    const auto bad = solver.checkStability();
    ASSERT_TRUE(bad.has_value());
    EXPECT_EQ(bad->reason, "cavitation");
    EXPECT_EQ(bad->kind, "boundary");
    EXPECT_DOUBLE_EQ(bad->value, 1.01 * pMin);
    EXPECT_EQ((Vec3d{bad->x, bad->y, bad->z}), x);
  }
  v.p[wall] = 0.99 * pMin; // above the limit: no stop
  sph::FluidSolver<double> solver(exec(), s, store);
  EXPECT_FALSE(solver.checkStability().has_value());
}

// The covered mask (FluidSolver::useCoveredMask, solids/CoveredSymmetryParticles.hpp): a
// symmetry particle marked covered after the sort keeps the values its caller gave it
// through both evaluations of (27) and carries them into the fluid's sums (other values,
// another fluid step); a covered particle below the tensile limit does not stop the run
// (an uncovered one does) and the diagnostics count it.
TEST_P(FluidStep, ACoveredSymmetryParticleKeepsItsValuesInTheSums)
{
  const double delta0 = 0.05;
  const geometry::BoxDomain d = test::cavity({0.5, 0.5, 0.1});
  sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
  const test::Store store = test::boxStore(d, delta0, s.rho0);
  const double pMin = -s.rho0 * s.cs * s.cs / s.gamma;
  const Vec3d uWild{300, -200, 0};
  // One step by its phases; `mark`: the mask is in use and holds the chosen particle;
  // `wild`: that particle holds pWild, uWild after the sort.
  // `pWild`: its pressure then (the check before the step: `stop`).
  const auto run = [&](bool mark, bool wild, double pWild, std::optional<sph::FluidSolverInstability>* stop = nullptr,
                       sph::FluidSolverDiagnostics* diag = nullptr) {
    sph::FluidSolver<double> solver(exec(), s, store);
    if (mark)
      solver.useCoveredMask();
    solver.sortParticles();
    solver.buildNeighbours();
    // The symmetry particle of the upper z face nearest the middle of the face: fluid all round.
    const test::Store h(solver.store(), parallel::Backend::cpu);
    const auto c = h.cview();
    Index k = -1;
    const Vec3d mid{0.25, 0.25, 0.1};
    for (Index i = 0; i < h.size(); ++i)
      if (c.kind[i] == particles::ParticleKind::symmetry && c.normal[i].z < 0 &&
          (k < 0 || norm(c.position[i] - mid) < norm(c.position[k] - mid)))
        k = i;
    EXPECT_GE(k, 0);
    const parallel::Backend b = exec().backend, cpu = parallel::Backend::cpu;
    if (mark) {
      std::vector<std::int32_t> m(static_cast<std::size_t>(h.size()), 0);
      m[static_cast<std::size_t>(k)] = 1;
      parallel::copyBytes(b, solver.coveredMask().data(), cpu, m.data(), m.size() * sizeof(std::int32_t));
    }
    if (wild) {
      auto f = solver.fields();
      parallel::copyBytes(b, f.p.data() + k, cpu, &pWild, sizeof(double));
      parallel::copyBytes(b, f.velocity.data() + k, cpu, &uWild, sizeof(Vec3d));
    }
    if (stop)
      *stop = solver.checkStability();
    test::stepFromRates(solver);
    if (diag)
      *diag = solver.diagnostics();
    test::Store out(solver.store(), parallel::Backend::cpu);
    if (mark && wild) { // kept through both evaluations
      const auto o = out.cview();
      EXPECT_EQ(o.p[k], pWild);
      EXPECT_EQ(o.velocity[k], uWild);
    }
    return out;
  };
  const auto fluidState = [](const test::Store& st) {
    const auto c = st.cview();
    std::vector<double> v;
    for (Index i = 0; i < st.size(); ++i)
      if (c.kind[i] == particles::ParticleKind::fluid)
        v.insert(v.end(), {c.position[i].x, c.position[i].y, c.position[i].z, c.velocity[i].x, c.velocity[i].y,
                           c.velocity[i].z, c.rho[i], c.p[i]});
    return v;
  };
  std::optional<sph::FluidSolverInstability> stop;
  sph::FluidSolverDiagnostics diag;
  const double pHigh = 3e4; // far from the fluid's, with a finite density by (4)
  const std::vector<double> covered = fluidState(run(true, false, pHigh));
  const std::vector<double> coveredWild = fluidState(run(true, true, pHigh, nullptr, &diag));
  EXPECT_NE(covered, coveredWild) << "a covered particle's values must enter the fluid's sums";
  EXPECT_EQ(diag.coveredSymmetry, 1);
  const std::vector<double> plain = fluidState(run(false, false, pHigh, nullptr, &diag));
  EXPECT_EQ(diag.coveredSymmetry, -1) << "no mask: not tracked";
  EXPECT_NE(plain, covered) << "(27) at the particle must give another step than its kept values";
  run(true, true, 1.01 * pMin, &stop);
  EXPECT_FALSE(stop.has_value()) << "a covered particle was checked for cavitation";
  run(false, true, 1.01 * pMin, &stop);
  ASSERT_TRUE(stop.has_value()) << "the same particle uncovered must stop the run";
  EXPECT_EQ(stop->reason, "cavitation");
}

// The quick cavity's slab (2 delta0 between symmetry z faces, R = 3 delta0: images of
// images) with the wall images gcsphFillFluid writes: after 20 steps each image has the p
// and rho of the wall particle at its reflection into the box (its own (25) would differ:
// a cut support), the run is stable, and the lid drives the flow.
TEST_P(FluidStep, WallImagesCarryTheirPartnersValues)
{
  const double delta0 = 0.05;
  const geometry::BoxDomain d = test::cavity({1, 1, 0.1});
  const sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
  sph::FluidSolver<double> solver(exec(), s, test::boxStore(d, delta0, 1000, {}, s.support * delta0));
  for (int k = 0; k < 20; ++k) {
    solver.step();
    const auto bad = solver.checkStability();
    ASSERT_FALSE(bad.has_value()) << "step " << k + 1 << ": " << bad->reason << " at particle " << bad->particle;
  }
  const test::Store h(solver.store(), parallel::Backend::cpu);
  const auto c = h.cview();
  const auto a = solver.acceleration();
  std::vector<Vec3d> accel(a.size());
  parallel::copyBytes(parallel::Backend::cpu, accel.data(), exec().backend, a.data(), a.size() * sizeof(Vec3d));
  int images = 0;
  for (Index i = 0; i < h.size(); ++i) {
    const Vec3d x = c.position[i];
    if (c.kind[i] != particles::ParticleKind::wall || (x.z > -1e-9 && x.z < 0.1 + 1e-9))
      continue;
    ++images;
    Vec3d y = x; // unfolded into the slab: reflected in z = 0 and z = 0.1 until inside
    int reflections = 0;
    while (y.z < -1e-9 || y.z > 0.1 + 1e-9) {
      y.z = y.z < 0 ? -y.z : 0.2 - y.z;
      ++reflections;
    }
    Index j = -1;
    for (Index k = 0; k < h.size() && j < 0; ++k)
      if (c.kind[k] == particles::ParticleKind::wall && norm(c.position[k] - y) < 1e-9)
        j = k;
    ASSERT_GE(j, 0) << "no partner for the image at " << x.x << " " << x.y << " " << x.z;
    EXPECT_EQ(c.p[i], c.p[j]) << "image at " << x.x << " " << x.y << " " << x.z;
    EXPECT_EQ(c.rho[i], c.rho[j]);
    // a = grad^c p / rho, read by L2 of (14) at every neighbour: the partner's, reflected.
    const Vec3d aj = accel[std::size_t(j)];
    EXPECT_EQ(accel[std::size_t(i)], (Vec3d{aj.x, aj.y, reflections % 2 ? -aj.z : aj.z}));
  }
  EXPECT_EQ(images, 672);
  EXPECT_GT(maxFluidSpeed(h), 0.02);
}

TEST_P(FluidStep, AWallImageWithoutAPartnerIsNamed)
{
  const double delta0 = 0.05;
  const geometry::BoxDomain d = test::cavity({1, 1, 0.1});
  const sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
  test::Store store = test::boxStore(d, delta0, 1000, {}, s.support * delta0);
  auto v = store.view();
  Index image = -1;
  for (Index i = 0; i < store.size() && image < 0; ++i)
    if (v.kind[i] == particles::ParticleKind::wall && v.position[i].z < -0.01)
      image = i;
  ASSERT_GE(image, 0);
  v.position[image].x += 0.1 * delta0; // its reflection now meets no wall particle
  try {
    sph::FluidSolver<double> solver(exec(), s, store);
    solver.step();
    FAIL() << "an image without a partner must stop the solver";
  } catch (const core::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("lies beyond a symmetry face"), std::string::npos) << what;
    EXPECT_NE(what.find("mirror image"), std::string::npos) << what;
  }
}

// symmetryPlanes mirror (MirroredNeighbourView.hpp; its own test checks the sums against an
// explicitly mirrored domain): on the test cavity between symmetry z faces, 6 layers thick,
// the run goes 100 steps stably, differs from the layer's run (the setting reaches the
// passes) and stays close to it (the same flow): kinetic energy within 2 %.
TEST_P(FluidStep, MirroredSymmetryPlanesRunTheCavityCloseToTheLayer)
{
  const double delta0 = 0.05;
  const geometry::BoxDomain d = test::cavity({1, 1, 0.3});
  double energy[2] = {0, 0};
  for (const bool mirror : {false, true}) {
    sph::FluidSolverSettings s = test::cavitySettings(d, delta0);
    s.mirrorSymmetryPlanes = mirror;
    sph::FluidSolver<double> solver(exec(), s, test::boxStore(d, delta0, 1000));
    for (int k = 0; k < 100; ++k) {
      solver.step();
      const auto bad = solver.checkStability();
      ASSERT_FALSE(bad.has_value()) << (mirror ? "mirror" : "layer") << " step " << k + 1 << ": " << bad->reason;
    }
    energy[mirror ? 1 : 0] = solver.diagnostics().kineticEnergy;
  }
  std::printf("[mirror planes] kinetic energy after 100 steps: layer %.9g J, mirror %.9g J\n", energy[0], energy[1]);
  EXPECT_NE(energy[0], energy[1]);
  EXPECT_NEAR(energy[1], energy[0], 0.02 * energy[0]);
}

INSTANTIATE_TEST_SUITE_P(Backends, FluidStep, ::testing::ValuesIn(test::allBackends()), test::backendParamName);
