// The coupled step (solids::CoupledSolver) on a sphere in a closed box at delta0 = 1 mm
// (CoupledCaseSupport.hpp), and the penetration guard at the bodies (SolidSurfaceGuard):
// - a FIXED sphere in a fluid at rest under gravity on the fluid (constant/g applyToFluid
//   yes) feels the buoyancy -rho0 V g within 1 %, g down and up: hydrostatic start
//   (p = rho0 g.(x - x_top)), loads measured on it and again after 20 steps;
// - a neutrally buoyant FREE sphere in the same fluid stays at rest: |v| < 1 % of g t after
//   40 steps (the net force is the 1 % of the buoyancy test at most) and it moves less
//   than 1e-3 delta0;
// - a heavy free sphere (rho_s = 2 rho0, gravity on the solid only, the paper's setting)
//   sinks, slower than without the fluid's reaction (a = (1 - rho0/rho_s) g), and a run
//   of 16 steps equals 8 + 8 steps restarted from the store and <time>/solids bit for bit;
// - the guard puts a fluid particle that came too close to (or into) a body back at
//   delta0/4 and removes its normal velocity into the body relative to the surface;
// - B, Bhat once per step (correctionTensors perStep) move it as at every stage, to 1e-6;
// - bad set-ups are errors; CPU and CUDA agree on a short coupled run (skips without a
//   device).
#include "solids/CoupledSolver.hpp"

#include "CoupledCaseSupport.hpp"
#include "common/Backends.hpp"
#include "core/Error.hpp"
#include "parallel/DeviceMemory.hpp"
#include "solids/SolidSurfaceGuard.hpp"
#include "sph/NeighbourSearch.hpp"
#include "sph/Shifting.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <limits>
#include <unistd.h>

using namespace gcsph;
using Eigen::Vector3d;

namespace {

using Solver = solids::CoupledSolver<double>;

Vector3d hydrodynamicForce(const solids::BodyLoads& l)
{
  return l.pressureForce + l.viscousForce;
}

double maxFluidSpeed(const particles::ParticleStore<double>& store)
{
  const particles::ParticleStore<double> h(store, parallel::Backend::cpu);
  double m = 0;
  for (Index i = 0; i < h.size(); ++i)
    if (h.cview().kind[i] == particles::ParticleKind::fluid)
      m = std::max(m, norm(h.cview().velocity[i]));
  return m;
}

template <class T> bool sameBytes(const parallel::DeviceArray<T>& a, const parallel::DeviceArray<T>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.bytes()) == 0;
}

} // namespace

TEST(CoupledSolver, FixedSphereFeelsTheBuoyancy)
{
  for (const double sign : {1.0, -1.0}) { // g down (-y), then up (+y)
    SCOPED_TRACE(::testing::Message() << "g = " << sign * -9.81 << " y");
    test::SphereInBox o;
    o.motion = solids::BodyMotion::fixed;
    o.gravity = Vector3d(0, -sign * 9.81, 0);
    o.gravityOnFluid = true;
    o.hydrostatic = true;
    const test::CoupledCase c = test::buildSphereInBox(o);
    Solver solver(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0);
    EXPECT_EQ(solver.buoyancyDensity(), 0.0) << "the fluid carries g: (28) is the weight alone";
    const double volume = c.bodies[0].body.volume;
    const Vector3d archimedes = -o.rho0 * volume * o.gravity;
    solver.measureLoads(0.0);
    const Vector3d f0 = hydrodynamicForce(solver.loads()[0]);
    std::printf("fixed sphere, g %+.2f y: hydrostatic start |F - B|/|B| = %.3g\n", -sign * 9.81,
                (f0 - archimedes).norm() / archimedes.norm());
    EXPECT_LT((f0 - archimedes).norm(), 0.01 * archimedes.norm()) << f0.transpose();
    EXPECT_EQ(solver.loads()[0].gravityForce, c.bodies[0].body.mass * o.gravity);
    double t = 0;
    for (int k = 0; k < 20; ++k, t += c.settings.dt) {
      solver.step(t);
      ASSERT_FALSE(solver.checkStability().has_value()) << "step " << k + 1;
    }
    const Vector3d f = hydrodynamicForce(solver.loads()[0]);
    std::printf("fixed sphere, g %+.2f y: after 20 steps |F - B|/|B| = %.3g, max fluid |u| = %.3g m/s\n", -sign * 9.81,
                (f - archimedes).norm() / archimedes.norm(), maxFluidSpeed(solver.store()));
    EXPECT_LT((f - archimedes).norm(), 0.01 * archimedes.norm()) << f.transpose();
    EXPECT_GT(f.dot(-o.gravity), 0.0) << "buoyancy points against g";
    const solids::RigidBodyState& s = solver.bodies()[0].state;
    EXPECT_EQ(s.position, o.centre) << "a fixed body never moves";
    EXPECT_EQ(s.velocity, Vector3d::Zero());
    EXPECT_EQ(s.angularVelocity, Vector3d::Zero());
    EXPECT_EQ(solver.bodyGuardInterventions(), 0);
  }
}

TEST(CoupledSolver, NeutrallyBuoyantFreeSphereStaysAtRest)
{
  test::SphereInBox o;
  o.density = o.rho0;
  o.gravityOnFluid = true;
  o.hydrostatic = true;
  const test::CoupledCase c = test::buildSphereInBox(o);
  Solver solver(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0);
  solver.measureLoads(0.0);
  const int steps = 40;
  double t = 0;
  for (int k = 0; k < steps; ++k, t += c.settings.dt) {
    solver.step(t);
    ASSERT_FALSE(solver.checkStability().has_value()) << "step " << k + 1;
  }
  const solids::RigidBodyState& s = solver.bodies()[0].state;
  const double g = o.gravity.norm();
  std::printf("neutrally buoyant sphere after %d steps (t = %.3g s): |v| = %.3g m/s = %.3g g t, |x - x0| = %.3g "
              "delta0, |omega| = %.3g 1/s\n",
              steps, t, s.velocity.norm(), s.velocity.norm() / (g * t), (s.position - o.centre).norm() / o.delta0,
              s.angularVelocity.norm());
  EXPECT_LT(s.velocity.norm(), 0.01 * g * t);
  EXPECT_LT((s.position - o.centre).norm(), 1e-3 * o.delta0);
  EXPECT_LT(s.angularVelocity.norm() * o.radius, 0.01 * g * t);
  EXPECT_LT(maxFluidSpeed(solver.store()), 0.01 * g * t);
  EXPECT_EQ(solver.diagnostics().guardInterventions, 0);
}

TEST(CoupledSolver, HeavySphereSinksAndASplitRunEqualsOneRunBitwise)
{
  test::SphereInBox o;
  o.density = 2 * o.rho0; // gravity on the solid only: (28) with rho_f = rho0
  const test::CoupledCase c = test::buildSphereInBox(o);
  const double dt = c.settings.dt;
  Solver one(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0);
  EXPECT_EQ(one.buoyancyDensity(), o.rho0);
  for (int k = 0; k < 16; ++k)
    one.step(k * dt);
  const solids::RigidBodyState& s = one.bodies()[0].state;
  const double t = 16 * dt, free = (1 - o.rho0 / o.density) * o.gravity.norm() * t;
  std::printf("heavy sphere after 16 steps: v_y = %.4g m/s, (1 - rho0/rho_s) g t = %.4g m/s\n", s.velocity.y(), free);
  EXPECT_LT(s.velocity.y(), 0.0) << "it sinks";
  EXPECT_GT(s.velocity.y(), -free) << "the fluid's pressure holds it back (added mass)";
  EXPECT_LT(s.position.y(), o.centre.y());
  EXPECT_LT(std::abs(s.velocity.x()) + std::abs(s.velocity.z()), 1e-3 * std::abs(s.velocity.y()));

  Solver first(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0);
  for (int k = 0; k < 8; ++k)
    first.step(k * dt);
  // What a restart reads back: the store (binary fields are exact) and <time>/solids.
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("gcsphCoupledSolverTest-" + std::to_string(::getpid()));
  solids::writeSolidsState(file, first.records(), "8");
  const std::vector<solids::BodyRecord> back = solids::readSolidsState(file);
  std::filesystem::remove(file);
  const particles::ParticleStore<double> half(first.store(), parallel::Backend::cpu);
  Solver second(parallel::Exec::cpu(), c.settings, half, back, o.gravity, 8 * dt);
  for (int k = 8; k < 16; ++k)
    second.step(k * dt);
  const auto& a = one.store();
  const auto& b = second.store();
  EXPECT_TRUE(sameBytes(a.position(), b.position()));
  EXPECT_TRUE(sameBytes(a.velocity(), b.velocity()));
  EXPECT_TRUE(sameBytes(a.rho(), b.rho()));
  EXPECT_TRUE(sameBytes(a.p(), b.p()));
  EXPECT_TRUE(sameBytes(a.normal(), b.normal()));
  const solids::RigidBody &x = one.bodies()[0], &y = second.bodies()[0];
  EXPECT_EQ(x.state.position, y.state.position);
  EXPECT_EQ(x.state.orientation.coeffs(), y.state.orientation.coeffs());
  EXPECT_EQ(x.state.velocity, y.state.velocity);
  EXPECT_EQ(x.state.angularVelocity, y.state.angularVelocity);
  EXPECT_EQ(one.loads()[0].pressureForce, second.loads()[0].pressureForce);
  EXPECT_EQ(one.loads()[0].viscousMoment, second.loads()[0].viscousMoment);
}

TEST(CoupledSolver, CorrectionsOncePerStepMoveTheSinkingSphereAsPerStage)
{
  // sphSchemes correctionTensors perStep (FluidSolverSettings::correctionsPerStep) in the
  // coupled step: its two evaluations of F share the first's V, B and Bhat as the fluid-only
  // step's do. The heavy sphere's velocity and loads after 16 steps agree with the
  // per-stage run's to 1e-6 of them (seen: 1e-9), and the runs are not the same (the
  // setting took effect).
  test::SphereInBox o;
  o.density = 2 * o.rho0;
  test::CoupledCase c = test::buildSphereInBox(o);
  const double dt = c.settings.dt;
  Solver perStage(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0);
  c.settings.correctionsPerStep = true;
  Solver perStep(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0);
  for (int k = 0; k < 16; ++k) {
    perStage.step(k * dt);
    perStep.step(k * dt);
  }
  const Vector3d va = perStage.bodies()[0].state.velocity, vb = perStep.bodies()[0].state.velocity;
  const Vector3d fa = hydrodynamicForce(perStage.loads()[0]), fb = hydrodynamicForce(perStep.loads()[0]);
  std::printf("per stage v_y %.9g, per step v_y %.9g; |F| %.6g, |dF| %.3g\n", va.y(), vb.y(), fa.norm(), (fa - fb).norm());
  EXPECT_LT(va.y(), 0.0);
  EXPECT_LT((va - vb).norm(), 1e-6 * va.norm());
  EXPECT_LT((fa - fb).norm(), 1e-6 * fa.norm());
  EXPECT_NE(va, vb) << "the per-step path is another path";
}

TEST(CoupledSolver, BadSetUpsAreErrors)
{
  test::SphereInBox o;
  o.gravityOnFluid = true;
  const test::CoupledCase c = test::buildSphereInBox(o);
  const auto exec = parallel::Exec::cpu();
  try {
    Solver(exec, c.settings, c.store, c.bodies, Vector3d(0, -9.8, 0), 0.0);
    FAIL() << "gravity on the fluid other than on the solids";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("constant/solidsDict"), std::string::npos) << e.what();
  }
  std::vector<solids::BodyRecord> two = c.bodies;
  two.push_back(c.bodies[0]);
  two[1].body.name = "lonely";
  try {
    Solver(exec, c.settings, c.store, two, o.gravity, 0.0);
    FAIL() << "a body without surface particles";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("body 'lonely'"), std::string::npos) << e.what();
  }
  try {
    Solver(exec, c.settings, c.store, {}, o.gravity, 0.0);
    FAIL() << "no bodies";
  } catch (const core::Error&) {
  }
  particles::ParticleStore<double> bad(c.store, parallel::Backend::cpu);
  bad.view().bodyId[bad.size() - 1] = 3;
  EXPECT_THROW(Solver(exec, c.settings, bad, c.bodies, o.gravity, 0.0), core::Error) << "bodyId of no body";
}

TEST(CoupledSolver, ABodyFasterThanSoundOrNaNStopsTheRun)
{
  test::SphereInBox o;
  const test::CoupledCase c = test::buildSphereInBox(o);
  std::vector<solids::BodyRecord> fast = c.bodies;
  fast[0].body.state.velocity = Vector3d(0, -1.5 * o.cs, 0);
  Solver solver(parallel::Exec::cpu(), c.settings, c.store, fast, o.gravity, 0.0);
  const auto bad = solver.checkStability();
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->kind, "body");
  EXPECT_EQ(bad->reason, "speed");
  EXPECT_EQ(bad->particle, 0);
  EXPECT_DOUBLE_EQ(bad->value, 1.5 * o.cs);
  EXPECT_DOUBLE_EQ(bad->y, o.centre.y());
  std::vector<solids::BodyRecord> nan = c.bodies;
  nan[0].body.state.angularVelocity.x() = std::numeric_limits<double>::quiet_NaN();
  nan[0].body.motion = solids::BodyMotion::fixed; // a free body checks its state on construction
  Solver still(parallel::Exec::cpu(), c.settings, c.store, nan, o.gravity, 0.0);
  const auto worse = still.checkStability();
  ASSERT_TRUE(worse.has_value());
  EXPECT_EQ(worse->reason, "NaN");
}

TEST(CoupledSolver, AStepThatTurnsABodyNaNEndsAndIsReported)
{
  // A fluid gone NaN around a free body makes its loads, then its state, NaN within the
  // step. The step must end (not throw on the body's orientation) so that checkStability
  // stops the run with the instability message and the last good time folder
  // (tests/stability: a body started at the speed of sound).
  test::SphereInBox o;
  const test::CoupledCase c = test::buildSphereInBox(o);
  particles::ParticleStore<double> broken(c.store, parallel::Backend::cpu);
  auto v = broken.view();
  for (Index i = 0; i < broken.size(); ++i)
    if (v.kind[i] == particles::ParticleKind::fluid)
      v.velocity[i].x = std::numeric_limits<double>::quiet_NaN();
  Solver solver(parallel::Exec::cpu(), c.settings, broken, c.bodies, o.gravity, 0.0);
  ASSERT_NO_THROW(solver.step(0.0));
  EXPECT_FALSE(solver.bodies()[0].state.velocity.allFinite()) << "the NaN reached the body";
  const auto bad = solver.checkStability();
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->reason, "NaN");
  EXPECT_NE(bad->kind, "body") << "the fluid, the cause, is named first";
}

TEST(Shifting, NeverPushesFluidTowardsASolidSurface)
{
  // A plate of solidSurface particles in z = 0 (normal +z), fluid at z = 0.5 (the fill's gap)
  // and a fluid particle 0.1 above one of them: its 1/r^2 weight in (17) pushes that one
  // down, into the plate, unless the component into the boundary is limited (Shifting.hpp).
  const double d0 = 1.0;
  std::vector<Vec3d> x;
  std::vector<particles::ParticleKind> kind;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) {
      x.push_back({double(i), double(j), 0.0});
      kind.push_back(particles::ParticleKind::solidSurface);
      for (int k = 0; k < 3; ++k) {
        x.push_back({double(i), double(j), 0.5 + k});
        kind.push_back(particles::ParticleKind::fluid);
      }
    }
  x.push_back({3.0, 3.0, 0.6});
  kind.push_back(particles::ParticleKind::fluid);
  const Index n = static_cast<Index>(x.size());
  particles::ParticleStore<double> store(parallel::Backend::cpu, n);
  auto v = store.view();
  for (Index i = 0; i < n; ++i) {
    v.position[i] = x[std::size_t(i)];
    v.kind[i] = kind[std::size_t(i)];
    v.normal[i] = kind[std::size_t(i)] == particles::ParticleKind::fluid ? Vec3d{} : Vec3d{0, 0, 1};
    v.mass[i] = double(i);
  }
  sph::PeriodicBox<double> box;
  box.lower = Vec3d{-4, -4, -4};
  box.length = Vec3d{14, 14, 12};
  const auto exec = parallel::Exec::cpu();
  sph::NeighbourSearch<double> search(exec, box, 3 * d0);
    store.reorder(exec, search.sort(store.position().cview()));
  search.buildCsr(store.position().cview());
  const auto c = store.cview();
  const auto nv = search.csr(c.position);
  parallel::DeviceArray<Vec3d> shift(exec.backend, n);
  for (const bool mirror : {true, false}) {
    SCOPED_TRACE(mirror ? "keepOff delta0/2 (the solver's, boundaries mirror)"
                        : "keepOff infinite (boundaries particles)");
    sph::ShiftingInputs<double> in{c.kind, c.normal, 3 * d0, d0, 0.01, mirror ? d0 / 2 : INFINITY, mirror, box};
    in.mirrorBoxFaces = false; // no box face near the plate: the plate alone bounds the fluid
    parallel::parallelFor(exec, n,
                          sph::ShiftingDisplacement<double, sph::CsrNeighbourView<double>>{nv, in, shift.view()});
    int checked = 0;
    for (Index i = 0; i < n; ++i) {
      if (c.kind[i] != particles::ParticleKind::fluid || c.position[i].z != 0.5)
        continue;
      // Each fluid particle of the first layer ends at least keepOff (delta0/2) from the
      // plate, or where it was when it is there already: no downward shift.
      EXPECT_GE(shift.view()[i].z, 0.0) << "particle at (" << c.position[i].x << " " << c.position[i].y << ")";
      ++checked;
    }
    EXPECT_EQ(checked, 49);
  }
  // The control: with no boundary counted as near (nearDistance 0) the particle under the
  // close one is pushed down, towards the plate: the check above sees what it guards.
  sph::ShiftingInputs<double> off{c.kind, c.normal, 3 * d0, 0.0, 0.01, d0 / 2, false, box};
  parallel::parallelFor(exec, n,
                        sph::ShiftingDisplacement<double, sph::CsrNeighbourView<double>>{nv, off, shift.view()});
  int found = 0;
  for (Index i = 0; i < n; ++i)
    if (c.kind[i] == particles::ParticleKind::fluid && c.position[i] == (Vec3d{3, 3, 0.5})) {
      EXPECT_LT(shift.view()[i].z, 0.0);
      ++found;
    }
  EXPECT_EQ(found, 1);
}

TEST(SolidSurfaceGuard, PutsFluidBackAtTheClearanceAndStopsItsMotionIntoTheBody)
{
  // A plate of surface particles in z = 0 (normal +z, dS = delta0^2, moving with
  // u = (0, 0, -0.5)), 5 x 5 samples at (i, j) delta0, and fluid particles near it; mass
  // tags the particles.
  const double d0 = 1.0, clearance = d0 / 4;
  struct Probe {
    Vec3d x, u;
    bool acts;
    Vec3d x1, u1; // expected after the guard
  };
  const std::vector<Probe> probes = {
      {{2.3, 2.1, 0.1}, {1, 0, -1}, true, {2.3, 2.1, clearance}, {1, 0, -0.5}},  // too close, moving in
      {{1.6, 2.4, -0.2}, {0, 0, 0.2}, true, {1.6, 2.4, clearance}, {0, 0, 0.2}}, // inside, moving out: kept
      {{2.0, 2.0, 0.3}, {0, 0, -1}, false, {2.0, 2.0, 0.3}, {0, 0, -1}},         // beyond the clearance
      {{5.6, 2.0, 0.0}, {0, 0, -1}, false, {5.6, 2.0, 0.0}, {0, 0, -1}},         // beside the plate's edge
  };
  const Index ns = 25, n = ns + static_cast<Index>(probes.size());
  particles::ParticleStore<double> store(parallel::Backend::cpu, n);
  auto v = store.view();
  for (Index i = 0; i < n; ++i) {
    const bool surface = i < ns;
    v.position[i] = surface ? Vec3d{double(i % 5) * d0, double(i / 5) * d0, 0} : probes[std::size_t(i - ns)].x;
    v.velocity[i] = surface ? Vec3d{0, 0, -0.5} : probes[std::size_t(i - ns)].u;
    v.kind[i] = surface ? particles::ParticleKind::solidSurface : particles::ParticleKind::fluid;
    v.normal[i] = surface ? Vec3d{0, 0, 1} : Vec3d{};
    v.area[i] = surface ? d0 * d0 : 0.0;
    v.mass[i] = double(i);
    v.rho[i] = 1;
    v.p[i] = 0;
    v.bodyId[i] = surface ? 0 : -1;
  }
  sph::PeriodicBox<double> box;
  box.lower = Vec3d{-4, -4, -4};
  box.length = Vec3d{14, 14, 8};
  const auto exec = parallel::Exec::cpu();
  sph::NeighbourSearch<double> search(exec, box, 3 * d0);
    store.reorder(exec, search.sort(store.position().cview()));
  search.buildCsr(store.position().cview());
  const auto nv = search.csr(store.position().cview());
  parallel::DeviceArray<std::int32_t> scratch(exec.backend, n);
  parallel::Workspace ws(exec.backend);
  auto w = store.view();
  const Index acted = solids::solidSurfaceGuard<double>(
      exec, nv, solids::SolidSurfaceGuardInputs<double>{w.kind, w.normal, w.area, clearance}, w.position, w.velocity,
      scratch.view(), ws);
  EXPECT_EQ(acted, 2);
  for (Index i = 0; i < n; ++i) {
    const Index tag = static_cast<Index>(w.mass[i]);
    if (tag < ns) {
      EXPECT_EQ(w.velocity[i], (Vec3d{0, 0, -0.5})) << "surface particles are never moved";
      continue;
    }
    const Probe& pr = probes[std::size_t(tag - ns)];
    EXPECT_EQ(scratch.view()[i], pr.acts ? 1 : 0) << "probe " << tag - ns;
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(w.position[i][a], pr.x1[a], 1e-15) << "probe " << tag - ns << ", axis " << a;
      EXPECT_NEAR(w.velocity[i][a], pr.u1[a], 1e-15) << "probe " << tag - ns << ", axis " << a;
    }
  }
}

TEST(CoupledSolverCuda, AgreesWithTheCpu)
{
  GCSPH_SKIP_IF_UNAVAILABLE(parallel::Backend::cuda);
  test::SphereInBox o;
  o.density = 2 * o.rho0;
  const test::CoupledCase c = test::buildSphereInBox(o);
  Solver cpu(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0);
  Solver gpu(parallel::Exec{parallel::Backend::cuda}, c.settings, c.store, c.bodies, o.gravity, 0.0);
  for (int k = 0; k < 10; ++k) {
    cpu.step(k * c.settings.dt);
    gpu.step(k * c.settings.dt);
  }
  ASSERT_FALSE(gpu.checkStability().has_value());
  const solids::RigidBodyState &a = cpu.bodies()[0].state, &b = gpu.bodies()[0].state;
  const double v = a.velocity.norm();
  ASSERT_GT(v, 0.0);
  EXPECT_LT((a.velocity - b.velocity).norm(), 1e-6 * v);
  EXPECT_LT((a.position - b.position).norm(), 1e-9 * o.delta0);
  EXPECT_LT((a.angularVelocity - b.angularVelocity).norm() * o.radius, 1e-6 * v);
  const Vector3d fa = hydrodynamicForce(cpu.loads()[0]), fb = hydrodynamicForce(gpu.loads()[0]);
  EXPECT_LT((fa - fb).norm(), 1e-6 * fa.norm());
  const particles::ParticleStore<double> hg(gpu.store(), parallel::Backend::cpu);
  const auto ca = cpu.store().cview(), cb = hg.cview();
  ASSERT_EQ(ca.n, cb.n);
  double du = 0, dp = 0, pScale = 0;
  for (Index i = 0; i < ca.n; ++i) {
    du = std::max(du, norm(ca.velocity[i] - cb.velocity[i]));
    dp = std::max(dp, std::abs(ca.p[i] - cb.p[i]));
    pScale = std::max(pScale, std::abs(ca.p[i]));
  }
  EXPECT_LT(du, 1e-6 * maxFluidSpeed(cpu.store()) + 1e-15);
  EXPECT_LT(dp, 1e-6 * pScale + 1e-12);
}
