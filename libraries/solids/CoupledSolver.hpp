#pragma once
// CoupledSolver<Real>: the time step of gcsphSolve with rigid bodies (NUMERICS.md "Solids
// (2.6)", issue 5): a sph::FluidSolver for the fluid and the boundary particles, the bodies
// as host data in double (RigidBody.hpp), and the coupling between them. A case without
// bodies runs sph::FluidSolver alone (gcsphSolve): nothing of this costs it anything.
//
// One step from t to t + dt (the order of ARCHITECTURE.md, "Rigid bodies in the step"):
//   1. sort the particles by cell (FluidSolver::sortParticles);
//   2. solidSurfaceKinematics at the bodies' state f^n with their last accelerations: the
//      surface particles' x^n = x_b + R X, n = R N, u^n by (33) and (du/dt) of (25), into the
//      fluid solver's wall-acceleration array. Recomputed after the sort because that array
//      is not a field of the store (the sort does not carry it); x and n come out as they
//      were (the same function of the same state);
//   3. the neighbour list of the step, f^n of the fluid saved; with symmetry particles in
//      the case, those a body covers marked in the fluid solver's covered mask and given
//      their body surface's values (CoveredSymmetryParticles.hpp: the solid's mirror in the sums);
//   4. stage 1: the fluid's rates F(f^n) ((25) with the surface acceleration), the loads
//      L^n: (31)-(32) from the surface particles (HydrodynamicLoads) plus (28), then
//      predictBody (20) -> f*_b; solidSurfaceKinematics at f*_b (u*, the acceleration
//      F(f^n)_b); the fluid predictor (20);
//   5. stage 2: F(f*), the loads L*, correctBody (21)-(23) -> f^{n+1}_b; the fluid corrector
//      (21)-(22) and positions (23);
//   6. the bodies take f^{n+1} and L* (the loads of the step, written to <time>/solids),
//      their acceleration for the next step's stage 1 is (34)-(35) at f^{n+1} under L*
//      (bodyAcceleration), and solidSurfaceKinematics places the surface at x^{n+1}, n^{n+1}
//      with u^{n+1};
//   7. shifting (17)-(19) (Shifting.hpp limits the component into any boundary neighbour,
//      solid-surface particles included); the guard at the bodies (SolidSurfaceGuard.hpp)
//      and then at the box faces (FluidStepGuard.hpp); the canonical order (fluid first).
//
// Why the next step's first acceleration is bodyAcceleration(f^{n+1}, L*) and not what
// correctBody returns (the rate at f*): it is a function of what <time>/solids holds (the
// state and the loads L*, both written in round-trip digits), so a run restarted from a
// time folder continues bit for bit as the uninterrupted one (CPU back-end). The two agree
// in the linear part (L*/m) and differ in the angular part only by the gyroscopic term at
// W^{n+1} instead of W*.
//
// Motion modes (RigidBodyMotion.hpp): free bodies (34)-(35) with every load; fixed bodies
// never move (their loads are measured, their surface stays put with u = 0); prescribed
// bodies follow their table. Gravity on the solids is constant/solidsDict's `gravity` through
// (28): F_s = (m - rho_f V) g with rho_f = rho0 where the fluid feels no gravity (the paper);
// where it does (constant/g applyToFluid yes: settings.gFluid) the fluid's pressure holds the
// buoyancy itself and (28) is the weight alone (rho_f = 0), and gFluid must then be the same
// vector as `gravity`.
//
// Stability of the explicit coupling (NUMERICS.md and the paper are silent; measured, and
// nothing added for it): (25) puts the surface particles' acceleration into their pressure
// (n.(du/dt) over the denominator of (25)), whose loads give the body's next acceleration,
// one stage later. That loop multiplies a change of acceleration by -G per stage, G the
// load's response per unit acceleration and body mass (a local added mass over the body's
// mass, about rho_f / rho_s times the fluid's depth seen by (25) over the body's size). It
// converges while G < 1. The settling cylinder's prism at delta0 = 5e-4 (r = 2.5 delta0)
// at rho_s / rho_f = 1.25 has G = 0.40 for a translation across its axis, 0 along it, and
// for a tilt 0.34 in tutorials/settlingCylinder -quick's 10 delta0 slab and 0.18 in the
// 4 delta0 slab of tests/solids/SymmetryPlaneTest.cpp; G scales with rho_f / rho_s,
// and the same case diverged at rho_s / rho_f = 0.45 (G = 1.11 by that scaling) and ran
// stably at 0.55 (G = 0.91). So a body lighter than about half the fluid's density, at that resolution,
// needs a remedy that is not here (the added mass moved to the left of (34)-(35), or
// sub-iterations of the stage). A surface particle with next to no fluid along its normal
// has a tiny denominator and so a huge G: that is what a face on a symmetry plane would
// be (SymmetryPlaneFaces.hpp: it gets no particles) and what the placement checks refuse
// (BodyPlacementChecks.hpp: no flat face closer than delta0 to a parallel domain face).
//
// Contact (issue 6; ARCHITECTURE.md "DEM contact"): with a DemScene (demScene of the case,
// built by the caller) the bodies touch each other and the box's walls. Each fluid stage
// holds its loads L (the hydrodynamic (31)-(32) plus (28)) over the DEM sub-steps of the
// step (DemStepper.hpp: about 20 per contact time, one when dt is shorter than that):
//   stage 1: a copy of the step's DemState (f^n) advances by dt under L^n; its mean contact
//            force and moment (the impulse over dt) are F_c, M_c of (34)-(35) in predictBody;
//   stage 2: the step's DemState advances by dt under L*; its means go into correctBody and
//            are the step's contact loads (<time>/solids, the series' contact columns); the
//            tangential springs thus advance once per step;
//   end:     a body that touched anything in stage 2 takes its position and orientation
//            from the DemState (the sub-steps resolved the collision's path, which the
//            step's trapezoid (23) cannot), its velocities from (22) as every body; the
//            DemState then takes the bodies' states, so both agree for the next step.
// A body that touched nothing in the step moves exactly as without contact, so a scene
// whose bodies stay apart runs bit for bit as one without the contact block. The scene's
// gravity is zero here: weight and buoyancy come with the held loads as (28). A restart
// continues bit for bit while bodies touch when restoreContact reads the tangential springs
// and the last two contact evaluations from <time>/contacts (ContactState.hpp), which the
// caller writes beside <time>/solids.
//
// The initial loads are those of the records (<time>/solids: zero at time 0, as
// gcsphMeshSolids writes them, which is what a fluid at rest with p = 0 exerts), with (28)
// recomputed; measureLoads() replaces them by the loads of the current fluid state (a test
// that starts from a hydrostatic pressure field).
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/StageTimer.hpp"
#include "parallel/Workspace.hpp"
#include "particles/ParticleStore.hpp"
#include "solids/BodyKinematicsTable.hpp"
#include "solids/DemStepper.hpp"
#include "solids/HydrodynamicLoads.hpp"
#include "solids/RigidBody.hpp"
#include "solids/RigidBodyMotion.hpp"
#include "solids/SolidsState.hpp"
#include "sph/FluidSolver.hpp"
#include "sph/FluidSolverDiagnostics.hpp"
#include "sph/FluidSolverSettings.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace gcsph::solids {

template <class Real> class CoupledSolver {
public:
  using Store = particles::ParticleStore<Real>;

  // `particles`: fluid and boundary particles with the bodies' solidSurface particles (a
  // store with a body frame; bodyId = index in `bodies`); `bodies`: their records at time
  // `time` (<time>/solids); `gravity`: constant/solidsDict's. Throws core::Error naming the
  // body or the setting: a solidSurface particle whose bodyId is none of the bodies
  // (checkBodyIds), a body without surface particles, surface particles without body-frame
  // fields, gFluid other than zero or `gravity`, a free body without positive mass or with
  // an inertia that is not symmetric positive definite (bodyAcceleration), and what
  // sph::FluidSolver throws. `contact`: the bodies' DEM scene (demScene), or none for no
  // contact; its bodies must be `bodies` (names, motion and mass in order; core::Error
  // otherwise) and its gravity is replaced by zero (see above).
  CoupledSolver(const parallel::Exec& exec, const sph::FluidSolverSettings& settings, const Store& particles,
                const std::vector<BodyRecord>& bodies, const Eigen::Vector3d& gravity, double time,
                std::optional<DemScene> contact = std::nullopt);

  // One step from time t to t + dt (see above). Throws what FluidSolver::step and the body
  // motion throw.
  void step(double t);

  // Replaces the bodies' loads and accelerations by those of the current fluid state at
  // time t (one evaluation of the fluid's rates; the fluid does not move, the boundary
  // particles' p and rho are set by (25)/(27)).
  void measureLoads(double t);

  // The fluid's instability stop (FluidSolver::checkStability), then the bodies': a body
  // whose state holds a NaN (reason "NaN") or whose speed exceeds cs ("speed"), kind "body",
  // particle = its bodyId, x y z its position. The fluid first: a body's state goes NaN
  // only through its loads, so the failing fluid or surface particle names the cause. A
  // step in which a body's state turns NaN ends normally (no throw) for this check.
  std::optional<sph::FluidSolverInstability> checkStability();
  // The fluid's diagnostics; guardInterventions counts the box faces' and the bodies'.
  sph::FluidSolverDiagnostics diagnostics();
  long long bodyGuardInterventions() const { return bodyGuardInterventions_; }
  std::vector<parallel::StageTimer::Stage> profile() { return fluid_.profile(); }

  // The bodies at the current time: state, the loads of the last step (or as given),
  // A_p and l_c as given; what <time>/solids holds.
  std::vector<BodyRecord> records() const;
  const std::vector<RigidBody>& bodies() const { return bodies_; }
  const std::vector<BodyLoads>& loads() const { return loads_; }
  // The acceleration each body's surface particles carry into the next step's stage 1.
  const std::vector<BodyAcceleration>& accelerations() const { return accelerations_; }
  // Surface particles per body.
  const std::vector<Index>& surfaceCounts() const { return surfaceCounts_; }
  // rho_f of (28): rho0, or 0 where the fluid carries gravity itself.
  double buoyancyDensity() const { return buoyancyDensity_; }
  const Eigen::Vector3d& gravity() const { return gravity_; }
  // Contact: whether there is a scene, and its stepper and state at the current time (the
  // contacts of the step's last sub-step: the contact log's rows, contactLogRows).
  bool hasContact() const { return dem_.has_value(); }
  const DemStepper& contactStepper() const;
  const DemState& contactState() const;
  // The contact state of <timeDir>/contacts, when the file exists (restoreContactState);
  // whether it was read. core::Error without contact.
  bool restoreContact(const std::filesystem::path& timeDir);

  const sph::FluidSolver<Real>& fluid() const { return fluid_; }
  // FluidSolver::renewNeighbours: the next step sorts and builds its neighbour list.
  void renewNeighbours() { fluid_.renewNeighbours(); }
  const Store& store() const { return fluid_.store(); }
  Index fluidCount() const { return fluid_.fluidCount(); }
  const parallel::Exec& exec() const { return fluid_.exec(); }
  sph::EquationOfState<Real> equationOfState() const { return fluid_.equationOfState(); }

private:
  std::vector<BodyLoads> measure();
  // Advances `state` by dt under the loads' hydrodynamic and (28) parts and puts the mean
  // contact force and moment into them.
  void addContact(DemState& state, std::vector<BodyLoads>& loads, double dt);
  void placeSurface(); // solidSurfaceKinematics from table_
  void markCovered();  // the covered symmetry particles (CoveredSymmetryParticles.hpp), if any can be

  sph::FluidSolver<Real> fluid_;
  std::vector<RigidBody> bodies_;
  std::vector<BodyLoads> loads_;
  std::vector<BodyAcceleration> accelerations_;
  std::vector<double> projectedArea_, characteristicLength_;
  std::vector<Index> surfaceCounts_;
  std::vector<BodyStage> predicted_, corrected_;
  Eigen::Vector3d gravity_;
  double buoyancyDensity_ = 0;
  BodyKinematicsTable<Real> table_;
  HydrodynamicLoads<Real> hydrodynamic_;
  parallel::DeviceArray<std::int32_t> guardScratch_;
  parallel::Workspace ws_;
  long long bodyGuardInterventions_ = 0;
  bool coverSymmetry_ = false; // the store has symmetry particles: the fluid's covered mask is in use
  std::optional<DemStepper> dem_;
  DemState demState_;
  std::vector<DemLoad> held_;
};

extern template class CoupledSolver<float>;
extern template class CoupledSolver<double>;

} // namespace gcsph::solids
