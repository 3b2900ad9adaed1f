#pragma once
// FluidSolver<Real>: the fluid part of gcsphSolve (issue 4): one time step of the
// gradient-corrected WCSPH scheme of NUMERICS.md on ONE ParticleStore holding the fluid
// and the boundary particles, written once for the CPU and CUDA back-ends.
//
// One step (step()):
//   1. the neighbour list: the stable sort by cell with the fluid first within each cell
//      (one sort on 2 cell + (kind != fluid): the order of a stable partition, fluid
//      particles first and then the boundary particles, each in the order they had,
//      followed by the stable sort by cell; SortByCell.hpp) and the CSR list
//      (positions are fixed during the two stages, so one list serves both evaluations of
//      F) -- every step, or, with a list skin s (FluidSolverSettings::neighbourListSkin),
//      only when a particle has moved s delta0 / 2 since the last build, after
//      renewNeighbours() and at the first step; the other steps keep the order and the list;
//   2. save f^n = (u, rho) of the fluid;
//   3. F(f^n), predictor (20); F(f*), corrector (21)-(22); p from (4) after each stage;
//   4. positions (23), shifting (17)-(19) (only fluid), the wall guard (FluidStepGuard.hpp).
// Between steps the store is in the order of the last sort; the written clouds are its
// fluid particles and then its boundary particles, each in that order, which is what the
// fluid-first order of step 1 makes of it: a run restarted from a time folder continues bit for
// bit as the uninterrupted run (on one back-end), with a list skin too when the writer
// called renewNeighbours() at the write (gcsphSolve does).
//
// One evaluation of F (evaluateRates), at the state the store holds:
//   V = m / rho for all; the correction pass B (10), Bhat (11), recomputed at EVERY stage
//   because the volumes change with rho (positions do not), or with correctionsPerStep
//   (FluidSolverSettings.hpp) at the first evaluation after buildNeighbours() only, the
//   later ones using its V, B and Bhat; grad^c u (Mat3) and
//   lap^c u for all, in one pass (VelocityDerivatives.hpp) or inside the correction pass;
//   boundary values from the current fluid values, in one pass (BoundaryValues.hpp):
//   wall and solid-surface p by (25), symmetry p and u by (27), boundary rho from the
//   inverse of (4) (their volumes enter the next stage), all from the FLUID neighbours with a
//   fluid-side B accumulated in that pass (FluidSideCorrection.hpp), then boundary particles
//   beyond a symmetry plane take their mirror partner's p and rho (MirrorPartners.hpp; the
//   map is made with the list); grad^c p and a = grad^c p / rho
//   for all, with L1 of (14) for the fluid (PressureGradient.hpp), the images' a then their
//   partners', reflected (with Gamma > 0: L2 reads it); then for the fluid d rho/dt
//   by (14) (Gamma = 0: (12)) and du/dt by (13).
// Boundary velocities of walls are what the store holds (0 or the lid velocity, from the
// time folder); the solver never changes them.
//
// Shifting uses the gradients of the last stage (at r^n, state f*) for the Taylor
// correction (18)-(19) and the step's neighbour list with the moved positions (Shifting.hpp).
//
// The phases of step() are public for a step that couples more to the fluid
// (solids::CoupledSolver: rigid bodies): step() is exactly
//   sortParticles(); buildNeighbours(); evaluateRates(); predictorStage(); evaluateRates();
//   correctorStage(); shiftParticles(); guardBoxFaces(); finishStep();
// and a caller may set the boundary particles' kinematics between them through fields()
// (positions, normals and velocities of solid-surface particles; never the fluid's) and
// wallAcceleration() (the (du/dt)_i of (25), once useWallAcceleration() has sized it). A
// fluid-only run never sizes that array and pays nothing for it.
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/StageTimer.hpp"
#include "parallel/Workspace.hpp"
#include "particles/ParticleStore.hpp"
#include "sph/BoundaryValues.hpp"
#include "sph/CorrectionTensors.hpp"
#include "sph/CsrNeighbourView.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/FluidSolverDiagnostics.hpp"
#include "sph/FluidSolverSettings.hpp"
#include "sph/Mat3.hpp"
#include "sph/MirrorPartners.hpp"
#include "sph/MirroredNeighbourView.hpp"
#include "sph/NeighbourSearch.hpp"
#include "sph/PeriodicBox.hpp"
#include "sph/QuinticKernel.hpp"
#include "sph/SymTensor3.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace gcsph::sph {

template <class Real> class FluidSolver {
public:
  using Store = particles::ParticleStore<Real>;

  // Takes the particles (any memory space; moved to exec's). Throws core::Error for bad
  // settings.
  FluidSolver(const parallel::Exec& exec, const FluidSolverSettings& settings, const Store& particles);

  // One time step (see above). Throws DomainCheckError if a particle left the box on a
  // non-periodic axis despite the guard (cannot happen with finite positions) or became NaN.
  void step();

  // The phases of step(), in its order (see above).
  void sortParticles();   // the fluid-first sort by cell (DomainCheckError as step), or nothing (header, 1.)
  void buildNeighbours(); // the step's CSR list at the current positions (or the kept one); saves f^n
  void evaluateRates();   // F at the state the store holds (the step's list)
  void predictorStage();  // (20)
  void correctorStage();  // (21)-(22), then the positions (23)
  void shiftParticles();  // (17)-(19) (nothing when beta = 0)
  void guardBoxFaces();   // FluidStepGuard at the box faces, counted
  void finishStep();      // closes the step's profile

  // Between the phases: writable fields of the store (same order as store()); the step's
  // neighbour list (valid from buildNeighbours() to finishStep()); grad^c u of every
  // particle from the last evaluateRates(); the box.
  typename Store::View fields() { return store_.view(); }
  const CsrNeighbourView<Real>& neighbours() const { return nv_; }
  parallel::Span<const Mat3<Real>> velocityGradient() const { return gradU_.cview(); }
  // a = grad^c p / rho of every particle from the last evaluateRates() (the mirror images':
  // their partners', reflected, where Gamma > 0).
  parallel::Span<const Vec3<Real>> acceleration() const { return accel_.cview(); }
  const PeriodicBox<Real>& box() const { return box_; }
  // The boundary acceleration (du/dt)_i of (25), one entry per particle in the store's
  // order (size 0, i.e. zero everywhere, until useWallAcceleration()). The caller fills it
  // after every sortParticles(): it is not a field of the store and is not reordered.
  void useWallAcceleration();
  parallel::Span<Vec3<Real>> wallAcceleration() { return wallAccel_.view(); }
  // The covered mask (solids/CoveredSymmetryParticles.hpp): 1 for a symmetry particle a
  // body covers, one entry per particle in the store's order (size 0, nothing covered,
  // until useCoveredMask()). The caller fills it (and the particles' values) after every
  // sortParticles() and before the step's first evaluateRates(); a covered particle keeps
  // its values through (27) (it stays in the sums), is no fallback and is not checked for
  // cavitation.
  void useCoveredMask();
  parallel::Span<std::int32_t> coveredMask() { return covered_.view(); }
  // Starts a named stage of the profile (a string literal) for work done between phases.
  void markStage(const char* name) { timer_.mark(name); }

  // The instability stop (NUMERICS.md, Diagnostics): a boundary particle whose pressure
  // (25)/(27) is at or below the tensile limit -rho0 cs^2/gamma of (4) (checked first: its
  // density is then 0, its volume infinite, and NaN reaches the fluid within the step), or NaN,
  // |rho/rho0 - 1| > densityLimit or |u| > cs on a fluid particle. Empty when the state is good.
  std::optional<FluidSolverInstability> checkStability();

  FluidSolverDiagnostics diagnostics();

  // Device time per stage of step(), checkStability() and diagnostics() since the start,
  // when settings.profile is on (empty otherwise). Waits for queued work.
  std::vector<parallel::StageTimer::Stage> profile() { return timer_.totals(); }

  // The particles, in the order of the last sort (see the header), between steps.
  const Store& store() const { return store_; }
  Index fluidCount() const { return nFluid_; }  // how many of them are fluid
  // The next step sorts and builds its list whatever the particles' motion (with a list
  // skin; without one every step does): call it where a run may be restarted (a write).
  void renewNeighbours() { listValid_ = false; }
  // How many times the neighbour list was built since the start.
  long long neighbourListBuilds() const { return listBuilds_; }
  const FluidSolverSettings& settings() const { return settings_; }
  const parallel::Exec& exec() const { return exec_; }
  EquationOfState<Real> equationOfState() const { return eos_; }

  // The specialised path (FluidSolverSettings::specialisedKernels) for this box: no
  // periodic axis, so the neighbour build and the step's passes go without the minimum
  // image. false: the general path.
  bool nonPeriodicPath() const { return settings_.specialisedKernels && !box_.anyPeriodic(); }
  // The stored neighbour list's layout (the setting, or the back-end's default).
  NeighbourListLayout neighbourListLayout() const { return search_.csrList().layout(); }

private:
  // The symmetry faces of the settings as the boundary values' mirror planes.
  MirrorPlanes<Real> mirrorPlanes(parallel::Span<const Vec3<Real>> positions) const;
  template <class NV> void evaluateRatesOn(const NV& nv);
  template <class NV> void shiftParticlesOn(const NV& nv);

  parallel::Exec exec_;
  FluidSolverSettings settings_;
  Store store_;
  Index nFluid_ = 0;
  Real halfSkin_ = 0;        // the motion after which a list with a skin is rebuilt [m]
  bool listValid_ = false;   // the list (and the order) may be kept for the next step
  bool relist_ = true;       // this step sorted and builds its list
  bool correctionsOfThisStep_ = false; // B, Bhat and V were built since buildNeighbours()
  long long listBuilds_ = 0;
  EquationOfState<Real> eos_;
  QuinticKernel<Real> kernel_;
  PeriodicBox<Real> box_;
  NeighbourSearch<Real> search_;
  CsrNeighbourView<Real> nv_{};
  parallel::Workspace ws_;
  template <class T> using Array = parallel::DeviceArray<T>;
  Array<Real> volume_, rho0_, drhodt_, pNew_, l1_;
  Array<Vec3<Real>> u0_, dudt_, lapU_, gradP_, accel_, uNew_, shift_;
  Array<Vec3<Real>> wallAccel_; // (du/dt) of (25); size 0 unless useWallAcceleration()
  Array<std::int32_t> covered_;  // covered symmetry particles; size 0 unless useCoveredMask()
  // Boundary particles beyond a symmetry face and their partners (MirrorPartners.hpp): the
  // partner's index, -1 for none; size 0 where the store has no such particle.
  Array<Index> mirrorPartner_;
  Array<std::int32_t> mirrorFlips_; // the axes along which each image's reflection flips vectors
  void checkMirrorPartners() const; // at the first list: every particle beyond a plane has one
  Real mirrorTolerance() const { return static_cast<Real>(1e-3 * settings_.delta0); }
  Array<Mat3<Real>> gradU_;
  Array<SymTensor3<Real>> b_, bhat_;
  Array<std::int32_t> flags_, boundaryFellBack_, intervened_;
  parallel::StageTimer timer_;
};

extern template class FluidSolver<float>;
extern template class FluidSolver<double>;

} // namespace gcsph::sph
