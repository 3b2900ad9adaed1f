#include "DemRun.hpp"
#include "LogNumbers.hpp"

#include "core/Error.hpp"
#include "core/TimeFolderWriter.hpp"
#include "core/TimeName.hpp"
#include "io/ContactLogWriter.hpp"
#include "io/SolidsSeriesWriter.hpp"
#include "solids/ContactLogRows.hpp"
#include "solids/ContactState.hpp"
#include "solids/DemStepper.hpp"
#include "solids/SolidsSeriesRows.hpp"

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace gcsph::solve {

int runPureDem(const core::CaseDirectory& caseDir, const SolveControl& control, const core::CaseDirectory::Time& start,
               const SolidsControl& bodies, core::Log& log, const volatile std::sig_atomic_t& stop)
{
  if (!bodies.contact)
    throw core::Error("the start time " + start.name + " has bodies but no fluid cloud (lagrangian/fluid), and " +
                      bodies.solidsDictFile +
                      " has no contact block: run gcsphFillFluid for a coupled run, or add a contact block for a "
                      "pure DEM run");
  std::vector<solids::BodyRecord> records = bodies.bodies;
  std::vector<solids::RigidBody> rigid;
  for (const auto& r : records)
    rigid.push_back(r.body);
  solids::DemScene scene = *bodies.contact;
  solids::adoptBodies(scene, rigid);
  scene.gravity = bodies.gravity; // the weight; no fluid, no buoyancy
  solids::DemStepper dem(scene);
  std::vector<solids::RigidBodyState> states;
  for (const auto& r : records)
    states.push_back(r.body.state);
  solids::DemState state = dem.start(std::move(states), start.value);
  if (solids::restoreContactState(caseDir.timePath(start.name), dem.scene(), state))
    log.info("Contact state (tangential springs, the last two contact evaluations) from " +
             solids::contactStatePath(caseDir.timePath(start.name)).string());

  const double dt = control.fluid.dt;
  const long long nSteps = stepsToEnd(control, start.value);
  log.info("Pure DEM (no fluid cloud at " + start.name + "): " + std::to_string(records.size()) + " bodies, " +
           std::to_string(dem.scene().walls.size()) + " walls, gravity " + vec(scene.gravity) +
           " m/s^2 (weight only), step " + num(dt, 8) +
           " s in sub-steps of at most " + num(dem.substep()) + " s, " + std::to_string(nSteps) + " steps to endTime " +
           num(control.endTime));
  if (nSteps == 0) {
    log.info("Start time " + start.name + " is at or after endTime " + num(control.endTime) + ": nothing to do");
    return 0;
  }
  // A record's loads: the weight (28) with rho_f = 0 and the contact's.
  const auto setLoads = [&](solids::BodyRecord& r, const solids::DemLoad& contact) {
    r.loads = solids::BodyLoads{};
    if (r.body.motion == solids::BodyMotion::free)
      r.loads.gravityForce = r.body.mass * scene.gravity;
    r.loads.contactForce = contact.force;
    r.loads.contactMoment = contact.moment;
  };
  // At the start the records' own contact loads (zero at time 0; a restart's last step's).
  for (auto& r : records)
    setLoads(r, {r.loads.contactForce, r.loads.contactMoment});
  std::vector<io::SolidsSeriesWriter> series;
  for (const auto& r : records) {
    // The header carries constant/transportProperties as every series does (gcsphDrag reads it).
    series.emplace_back(caseDir.root(), start.name,
                        solids::seriesHeader(r, control.fluid.rho0, control.fluid.nu, scene.gravity));
    series.back().writeRow(solids::seriesRow(start.value, r));
  }
  io::ContactLogWriter contacts(caseDir.root(), start.name);
  contacts.writeRows(solids::contactLogRows(dem.scene(), state, start.value));
  log.info("Bodies' time series in " + series.front().path().parent_path().string() + ", contact log " +
           contacts.path().string());

  WriteSchedule schedule(control, start.value, nSteps);
  const auto wallStart = std::chrono::steady_clock::now();
  for (long long step = 1; step <= nSteps; ++step) {
    const std::vector<solids::DemLoad> contact = dem.advance(state, dt);
    const double t = start.value + static_cast<double>(step) * dt;
    state.time = t;
    for (std::size_t b = 0; b < records.size(); ++b) {
      setLoads(records[b], contact[b]);
      records[b].body.state = state.bodies[b];
    }
    for (const auto& r : records)
      if (!r.body.state.position.allFinite() || !r.body.state.velocity.allFinite())
        throw core::Error("the DEM run went unstable at step " + std::to_string(step) + ", time " + num(t, 10) +
                          ": body '" + r.body.name + "' has a NaN in its state. Nothing was written for this time.");
    const bool write = schedule.due(step, t);
    const bool stopNow = stop != 0;
    if (write || stopNow) {
      const std::string name = core::timeName(t, control.timePrecision);
      core::TimeFolderWriter writer(caseDir, name);
      solids::writeSolidsState(solids::solidsStatePath(writer.path()), records, name);
      solids::writeContactState(solids::contactStatePath(writer.path()), dem.scene(), state, name);
      writer.commit();
      for (std::size_t b = 0; b < records.size(); ++b)
        series[b].writeRow(solids::seriesRow(t, records[b]));
      contacts.writeRows(solids::contactLogRows(dem.scene(), state, t));
      const solids::DemEnergy e = dem.energy(state);
      log.info("Wrote time " + name + ": " + std::to_string(state.contacts.size()) + " contacts, energy kinetic " +
               num(e.kinetic) + " J, potential " + num(e.potential) + " J, elastic " + num(e.elastic) + " J");
    }
    if (stopNow) {
      log.info("Stop requested (signal): wrote time " + core::timeName(t, control.timePrecision) +
               "; continue with startFrom latestTime");
      return 0;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  log.info("Pure DEM: " + std::to_string(nSteps) + " steps in " + num(wall, 3) + " s of wall time");
  return 0;
}

} // namespace gcsph::solve
