// CoupledSolver<Real>: the coupled step (CoupledSolver.hpp). Host code: the particle work
// runs in the launchers of FluidSolver, SolidSurfaceKinematics, SurfaceTraction and
// SolidSurfaceGuard (kernel sources).
#include "solids/CoupledSolver.hpp"

#include "core/Error.hpp"
#include "solids/ContactState.hpp"
#include "solids/CoveredSymmetryParticles.hpp"
#include "solids/SolidSurfaceGuard.hpp"
#include "solids/SolidSurfaceKinematics.hpp"
#include "solids/SurfaceTraction.hpp"

#include <algorithm>
#include <limits>
#include <string>

namespace gcsph::solids {

namespace {

using particles::ParticleKind;

bool finiteState(const RigidBodyState& s)
{
  return s.position.allFinite() && s.orientation.coeffs().allFinite() && s.velocity.allFinite() &&
         s.angularVelocity.allFinite();
}

std::string vectorText(const Eigen::Vector3d& v)
{
  return "(" + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + ")";
}

// Surface particles per body; throws for a body with none.
template <class Real>
std::vector<Index> countSurfaceParticles(const particles::ParticleStore<Real>& store,
                                         const std::vector<RigidBody>& bodies)
{
  const std::vector<ParticleKind> kind = store.kind().toHost();
  const std::vector<std::int32_t> id = store.bodyId().toHost();
  std::vector<Index> count(bodies.size(), 0);
  bool any = false;
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (kind[i] == ParticleKind::solidSurface) {
      ++count[static_cast<std::size_t>(id[i])]; // ids checked by checkBodyIds
      any = true;
    }
  if (any && !store.hasBodyFrame())
    throw core::Error("the particles have solidSurface particles but no body-frame fields (bodyPosition, "
                      "bodyNormal): run gcsphMeshSolids");
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (count[b] == 0)
      throw core::Error("body '" + bodies[b].name + "' (bodyId " + std::to_string(b) +
                        ") has no solidSurface particle in the boundary cloud: the fluid cannot act on it; run "
                        "gcsphMeshSolids and gcsphFillFluid again");
  return count;
}

} // namespace

template <class Real>
CoupledSolver<Real>::CoupledSolver(const parallel::Exec& exec, const sph::FluidSolverSettings& settings,
                                   const Store& particles, const std::vector<BodyRecord>& bodies,
                                   const Eigen::Vector3d& gravity, double time, std::optional<DemScene> contact)
    : fluid_(exec, settings, particles), gravity_(gravity), table_(exec.backend), hydrodynamic_(exec.backend),
      guardScratch_(exec.backend, particles.size()), ws_(exec.backend)
{
  if (bodies.empty())
    throw core::Error("coupled solver: no bodies (a case without bodies runs the fluid solver alone)");
  if (!gravity_.allFinite())
    throw core::Error("coupled solver: gravity " + vectorText(gravity_) + " is not finite");
  const Eigen::Vector3d gFluid(settings.gFluid.x, settings.gFluid.y, settings.gFluid.z);
  if (gFluid != Eigen::Vector3d::Zero() && gFluid != gravity_)
    throw core::Error("the body force on the fluid " + vectorText(gFluid) + " (constant/g, applyToFluid yes) " +
                      "differs from the gravity on the solids " + vectorText(gravity_) +
                      " (constant/solidsDict): with gravity on the fluid both must be the same vector");
  // (28): the fluid's hydrostatic pressure holds the buoyancy when the fluid feels g.
  buoyancyDensity_ = gFluid == Eigen::Vector3d::Zero() ? settings.rho0 : 0.0;
  for (const BodyRecord& r : bodies) {
    bodies_.push_back(r.body);
    loads_.push_back(r.loads);
    projectedArea_.push_back(r.projectedArea);
    characteristicLength_.push_back(r.characteristicLength);
  }
  const auto c = fluid_.store().cview();
  checkBodyIds(exec, c.kind, c.bodyId, static_cast<Index>(bodies_.size()));
  surfaceCounts_ = countSurfaceParticles(fluid_.store(), bodies_);
  fluid_.useWallAcceleration();
  {
    const std::vector<ParticleKind> kind = fluid_.store().kind().toHost();
    coverSymmetry_ = std::find(kind.begin(), kind.end(), ParticleKind::symmetry) != kind.end();
  }
  if (coverSymmetry_)
    fluid_.useCoveredMask();
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    loads_[b].gravityForce = weightAndBuoyancy(bodies_[b], buoyancyDensity_, gravity_);
    accelerations_.push_back(bodyAcceleration(bodies_[b], bodies_[b].state, loads_[b], time));
  }
  predicted_.resize(bodies_.size());
  corrected_.resize(bodies_.size());
  if (contact) {
    adoptBodies(*contact, bodies_);
    contact->gravity.setZero(); // (28) comes with the held loads
    dem_.emplace(std::move(*contact));
    std::vector<RigidBodyState> states;
    for (const RigidBody& b : bodies_)
      states.push_back(b.state);
    demState_ = dem_->start(std::move(states), time);
    held_.resize(bodies_.size());
  }
}

template <class Real> const DemStepper& CoupledSolver<Real>::contactStepper() const
{
  if (!dem_)
    throw core::Error("coupled solver: the case has no contact (no contact block in constant/solidsDict)");
  return *dem_;
}

template <class Real> const DemState& CoupledSolver<Real>::contactState() const
{
  contactStepper();
  return demState_;
}

template <class Real> bool CoupledSolver<Real>::restoreContact(const std::filesystem::path& timeDir)
{
  return restoreContactState(timeDir, contactStepper().scene(), demState_);
}

template <class Real> void CoupledSolver<Real>::addContact(DemState& state, std::vector<BodyLoads>& loads, double dt)
{
  fluid_.markStage("solids: contact (DEM sub-steps)");
  for (std::size_t b = 0; b < loads.size(); ++b) {
    held_[b].force = loads[b].pressureForce + loads[b].viscousForce + loads[b].gravityForce;
    held_[b].moment = loads[b].pressureMoment + loads[b].viscousMoment;
  }
  const std::vector<DemLoad> mean = dem_->advance(state, dt, held_);
  for (std::size_t b = 0; b < loads.size(); ++b) {
    loads[b].contactForce = mean[b].force;
    loads[b].contactMoment = mean[b].moment;
  }
}

template <class Real> std::vector<BodyLoads> CoupledSolver<Real>::measure()
{
  fluid_.markStage("solids: loads (31)-(32), (28)");
  const auto c = fluid_.store().cview();
  const SurfaceTractionInputs<Real> in{c.kind,
                                       c.bodyId,
                                       c.position,
                                       c.normal,
                                       c.area,
                                       c.p,
                                       c.rho,
                                       fluid_.velocityGradient(),
                                       static_cast<Real>(fluid_.settings().nu)};
  std::vector<BodyLoads> loads = hydrodynamic_(fluid_.exec(), c.n, in, bodies_, fluid_.box());
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    loads[b].gravityForce = weightAndBuoyancy(bodies_[b], buoyancyDensity_, gravity_);
  return loads;
}

template <class Real> void CoupledSolver<Real>::placeSurface()
{
  fluid_.markStage("solids: surface kinematics (33)");
  const auto c = fluid_.store().cview();
  const auto v = fluid_.fields();
  solidSurfaceKinematics<Real>(
      fluid_.exec(), c.n, table_.view(), SolidSurfaceInputs<Real>{c.kind, c.bodyId, c.bodyPosition, c.bodyNormal},
      SolidSurfaceOutputs<Real>{v.position, v.normal, v.velocity, fluid_.wallAcceleration()}, fluid_.box());
}

template <class Real> void CoupledSolver<Real>::markCovered()
{
  if (!coverSymmetry_)
    return;
  fluid_.markStage("solids: covered symmetry particles");
  const auto c = fluid_.store().cview();
  const auto v = fluid_.fields();
  markCoveredSymmetryParticles<Real>(fluid_.exec(), fluid_.neighbours(), CoveredSymmetryInputs<Real>{c.kind, c.normal},
                                     CoveredSymmetryOutputs<Real>{fluid_.coveredMask(), v.p, v.rho, v.velocity});
}

template <class Real> void CoupledSolver<Real>::step(double t)
{
  const double dt = fluid_.settings().dt;
  const std::size_t nb = bodies_.size();
  fluid_.sortParticles();
  table_.upload(bodies_, accelerations_);
  placeSurface(); // x^n, n^n, u^n and the last acceleration, in the sorted order
  fluid_.buildNeighbours();
  markCovered(); // at x^n: the solid's values in the step's sums

  fluid_.evaluateRates(); // F(f^n)
  std::vector<BodyLoads> first = measure();
  if (dem_) {
    DemState trial = demState_; // stage 1 from f^n; dropped after it
    addContact(trial, first, dt);
  }
  for (std::size_t b = 0; b < nb; ++b)
    predicted_[b] = predictBody(bodies_[b], first[b], t, dt); // (20)
  table_.upload(predicted_);
  placeSurface(); // u*, F(f^n)
  fluid_.predictorStage();

  fluid_.evaluateRates(); // F(f*)
  std::vector<BodyLoads> second = measure();
  if (dem_)
    addContact(demState_, second, dt);
  for (std::size_t b = 0; b < nb; ++b)
    corrected_[b] = correctBody(bodies_[b], predicted_[b], second[b], t, dt); // (21)-(23)
  fluid_.correctorStage();

  for (std::size_t b = 0; b < nb; ++b) {
    bodies_[b].state = corrected_[b].state;
    if (dem_ && bodies_[b].motion == BodyMotion::free &&
        (second[b].contactForce != Eigen::Vector3d::Zero() || second[b].contactMoment != Eigen::Vector3d::Zero())) {
      bodies_[b].state.position = demState_.bodies[b].position; // the sub-steps' path (see the header)
      bodies_[b].state.orientation = demState_.bodies[b].orientation;
    }
    loads_[b] = second[b];
    // A body whose state is no longer finite (the fluid around it blew up: its loads were
    // NaN) keeps it, with NaN accelerations, so that checkStability stops the run with the
    // instability message after this step; bodyAcceleration would throw on its
    // orientation first (tests/stability: the body started at the speed of sound).
    accelerations_[b] = finiteState(bodies_[b].state)
                            ? bodyAcceleration(bodies_[b], bodies_[b].state, loads_[b], t + dt)
                            : BodyAcceleration{Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()),
                                               Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())};
  }
  if (dem_) {
    for (std::size_t b = 0; b < nb; ++b)
      demState_.bodies[b] = bodies_[b].state;
    demState_.time = t + dt;
  }
  table_.upload(bodies_, accelerations_);
  placeSurface(); // x^{n+1}, n^{n+1}, u^{n+1}

  fluid_.shiftParticles();
  fluid_.markStage("solids: guard");
  {
    const auto c = fluid_.store().cview();
    const auto v = fluid_.fields();
    const Real clearance = static_cast<Real>(fluid_.settings().delta0 / 4);
    bodyGuardInterventions_ += solidSurfaceGuard<Real>(
        fluid_.exec(), fluid_.neighbours(), SolidSurfaceGuardInputs<Real>{c.kind, c.normal, c.area, clearance},
        v.position, v.velocity, guardScratch_.view(), ws_);
  }
  fluid_.guardBoxFaces();
  fluid_.finishStep();
}

template <class Real> void CoupledSolver<Real>::measureLoads(double t)
{
  fluid_.sortParticles();
  table_.upload(bodies_, accelerations_);
  placeSurface();
  fluid_.buildNeighbours();
  markCovered();
  fluid_.evaluateRates();
  loads_ = measure();
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    accelerations_[b] = bodyAcceleration(bodies_[b], bodies_[b].state, loads_[b], t);
  fluid_.finishStep();
}

template <class Real> std::optional<sph::FluidSolverInstability> CoupledSolver<Real>::checkStability()
{
  // The fluid first: a body's state goes NaN through its loads, so a failing fluid
  // particle names the cause; a body faster than cs in a sound fluid is reported below.
  if (auto fluid = fluid_.checkStability())
    return fluid;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBodyState& s = bodies_[b].state;
    const bool finite = finiteState(s);
    const double speed = s.velocity.norm();
    if (finite && !(speed > fluid_.settings().cs))
      continue;
    sph::FluidSolverInstability r;
    r.kind = "body";
    r.particle = static_cast<Index>(b);
    r.reason = finite ? "speed" : "NaN";
    r.value = finite ? speed : std::numeric_limits<double>::quiet_NaN();
    r.x = s.position.x();
    r.y = s.position.y();
    r.z = s.position.z();
    return r;
  }
  return std::nullopt;
}

template <class Real> sph::FluidSolverDiagnostics CoupledSolver<Real>::diagnostics()
{
  sph::FluidSolverDiagnostics d = fluid_.diagnostics();
  d.guardInterventions += bodyGuardInterventions_;
  return d;
}

template <class Real> std::vector<BodyRecord> CoupledSolver<Real>::records() const
{
  std::vector<BodyRecord> r;
  r.reserve(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    r.push_back(BodyRecord{bodies_[b], loads_[b], projectedArea_[b], characteristicLength_[b]});
  return r;
}

template class CoupledSolver<float>;
template class CoupledSolver<double>;

} // namespace gcsph::solids
