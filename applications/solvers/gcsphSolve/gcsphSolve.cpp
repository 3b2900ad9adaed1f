// gcsphSolve: the gradient-corrected WCSPH solver (DESIGN.md, Executables; issue 4: the
// fluid part, issue 5: the rigid bodies). Reads a case (SolveControl.hpp lists every
// setting and its default), the start time folder (clouds fluid and boundary), advances the
// fluid with sph::FluidSolver and writes time folders (TimeFolderWriter: atomic) with the
// same fields gcsphFillFluid writes, and postProcessing/diagnostics/<startTime>/diagnostics.dat,
// one row per write.
//
// Rigid bodies: when the start time folder holds `solids` (0/solids from gcsphMeshSolids,
// later times from this solver) the run is coupled (solids::CoupledSolver: the bodies'
// state from <start>/solids, the gravity on them from constant/solidsDict; SolidsControl.hpp).
// Every write then also puts the bodies' state and loads into <time>/solids, inside the
// time folder (written and renamed with it), and one row per body into
// postProcessing/solids/<startTime>/<body>.dat (io::SolidsSeriesWriter; a first row at the
// start time), and the write's log line names each body's hydrodynamic force (31) and
// velocity. With a `contact` block in constant/solidsDict the bodies touch each other and
// the walls (DEM sub-steps inside the step, CoupledSolver.hpp), and every write appends the
// contacts of that time to postProcessing/contacts/<startTime>/contacts.dat
// (io::ContactLogWriter: time, pair, features, overlap, forces, point, normal).
// Without `solids` the run is the fluid's alone, unchanged. With `solids`, a contact block
// and no fluid cloud at the start time (gcsphMeshSolids run, gcsphFillFluid not) the run is
// pure DEM (DemRun.hpp).
//
// Stops:
//   endTime reached                  -> last time written, exit 0
//   SIGINT / SIGTERM                 -> the step in progress is finished, that time is
//                                       written, exit 0 (restart with startFrom latestTime)
//   instability (NaN, |rho/rho0 - 1| > maxDensityVariation, |u| > cs)
//                                    -> one message naming step, time and worst particle,
//                                       nothing written (the last good time stays), exit 1
// Writes: by default on a host thread (controlDict writeInBackground yes,
// core/BackgroundTask.hpp): at a write time the step copies the particles to the host and
// takes the bodies' and the diagnostics' values, then runs on while the thread writes the
// clouds, commits the folder and appends the series rows, one write at a time, in order;
// "Wrote time" is logged once the folder is committed. Every stop above waits for the
// write in progress first (its failure is the run's error, exit 1), so the last written
// folder is whole. writeInBackground no writes in the step: the same files.
// Restart: startFrom latestTime continues from the last time folder; on the CPU a run
// split in two gives the same files, bit for bit, as one run (FluidSolver keeps its state
// in the store only, in the order the clouds are written; binary output is exact, ascii
// output is exact to the digits FieldIO writes); with bodies too (<time>/solids holds their
// state and last loads in round-trip digits, CoupledSolver.hpp says why that suffices),
// also while they touch (<time>/contacts holds the contact springs and last contact loads,
// solids/ContactState.hpp).
#include "DemRun.hpp"
#include "LogNumbers.hpp"
#include "SolidsControl.hpp"
#include "SolveControl.hpp"
#include "core/BackgroundTask.hpp"
#include "core/Banner.hpp"
#include "core/CaseDirectory.hpp"
#include "core/CommandLine.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/TimeFolderWriter.hpp"
#include "core/TimeName.hpp"
#include "io/ContactLogWriter.hpp"
#include "io/SolidsSeriesWriter.hpp"
#include "parallel/Backend.hpp"
#include "parallel/DeviceMemory.hpp"
#include "particles/CloudIO.hpp"
#include "particles/HostMirror.hpp"
#include "particles/ParticleSelection.hpp"
#include "particles/ParticleStore.hpp"
#include "solids/ContactLogRows.hpp"
#include "solids/ContactState.hpp"
#include "solids/CoupledSolver.hpp"
#include "solids/SolidsSeriesRows.hpp"
#include "solids/SolidsState.hpp"
#include "sph/FluidSolver.hpp"
#include "sph/MassCorrectionStability.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

using namespace gcsph;

namespace {

using solve::num;
using solve::vec;

// The explicit stability number of the mass correction (14) for the run's settings.
sph::MassCorrectionStability massCorrectionStability(const solve::SolveControl& c)
{
  return sph::massCorrectionStability(c.fluid.Gamma, c.fluid.dt, c.fluid.cs, c.fluid.delta0, c.fluid.support);
}

// The one piece of process-wide state: a signal can only set a flag (async-signal-safe).
volatile std::sig_atomic_t stopRequested = 0;

extern "C" void requestStop(int)
{
  stopRequested = 1;
}

template <class Real> using Store = particles::ParticleStore<Real>;

// The fluid (fluid = true) or the boundary particles of a host store, in its order (with
// its body frame, if it has one): the clouds of a time folder (FluidSolver.hpp says why
// this order makes a restart continue bit for bit).
template <class Real> Store<Real> particlesOfKind(const Store<Real>& all, bool fluid)
{
  std::vector<Index> indices;
  const auto kind = all.cview().kind;
  for (Index i = 0; i < all.size(); ++i)
    if ((kind[i] == particles::ParticleKind::fluid) == fluid)
      indices.push_back(i);
  return particles::selectParticles(all, indices);
}

template <class Real> class Run {
public:
  Run(const core::CaseDirectory& caseDir, const solve::SolveControl& control, const parallel::Exec& exec,
      const core::CaseDirectory::Time& start, const std::optional<solve::SolidsControl>& bodies, core::Log& log)
      : caseDir_(caseDir), control_(control), log_(log), start_(start)
  {
    const Store<Real> particles = particles::readFluidAndBoundary<Real>(caseDir.timePath(start.name));
    memoryBeforeSolver_ = parallel::memoryInUse(exec.backend);
    if (bodies)
      coupled_ = std::make_unique<solids::CoupledSolver<Real>>(exec, control.fluid, particles, bodies->bodies,
                                                               bodies->gravity, start.value, bodies->contact);
    else
      fluidOnly_ = std::make_unique<sph::FluidSolver<Real>>(exec, control.fluid, particles);
    const std::filesystem::path dir = caseDir.root() / "postProcessing" / "diagnostics" / start.name;
    std::filesystem::create_directories(dir);
    diagnosticsFile_ = dir / "diagnostics.dat";
    std::ofstream out(diagnosticsFile_, std::ios::trunc);
    out << "# gcsphSolve diagnostics (NUMERICS.md, Diagnostics), one row per write\n"
           "# time kineticEnergy maxU minRho/rho0 maxRho/rho0 fallbacksB fallbacksBhat boundaryFallbacks "
           "guardInterventions meanRho/rho0\n";
    out.close();
    if (!out)
      throw core::Error("cannot write " + diagnosticsFile_.string());
    if (coupled_)
      startBodies();
    mirror_ = std::make_unique<particles::HostMirror<Real>>(fluid().store());  // its memory, before the loop
  }

  int loop()
  {
    const double dt = control_.fluid.dt;
    const long long nSteps = solve::stepsToEnd(control_, start_.value);
    if (nSteps == 0) {
      log_.info("Start time " + start_.name + " is at or after endTime " + num(control_.endTime) + ": nothing to do");
      return 0;
    }
    log_.info("Time step " + num(dt, 8) + " s, " + std::to_string(nSteps) + " steps to endTime " +
              num(control_.endTime) + ", " + std::to_string(fluid().store().size()) + " particles (" +
              std::to_string(fluid().fluidCount()) + " fluid); kernels " +
              (fluid().nonPeriodicPath() ? "specialised (no periodic axis: no minimum image)" : "general") +
              ", neighbour list in " +
              (fluid().neighbourListLayout() == sph::NeighbourListLayout::slices ? "slices" : "rows") +
              (control_.fluid.neighbourListSkin > 0
                   ? ", kept until a particle has moved half its skin of " + num(control_.fluid.neighbourListSkin) +
                         " delta0"
                   : std::string(", built every step")));
    solve::WriteSchedule schedule(control_, start_.value, nSteps);
    const auto wallStart = std::chrono::steady_clock::now();
    auto lastReport = wallStart;
    for (long long step = 1; step <= nSteps; ++step) {
      if (coupled_)
        coupled_->step(start_.value + static_cast<double>(step - 1) * dt);
      else
        fluidOnly_->step();
      const double t = start_.value + static_cast<double>(step) * dt;
      if (step == 1)  // the solver's arrays and workspaces are all sized by its first step
        memoryAfterFirstStep_ = parallel::memoryInUse(fluid().exec().backend);
      reportFinishedWrite();
      if (const auto bad = checkStability()) {
        finishWrites();  // the last good time folder is complete before the run stops
        std::ostringstream os;
        os << "the simulation went unstable at step " << step << ", time " << num(t, 10) << ": ";
        if (bad->kind == "body")
          os << "body '" << coupled_->bodies()[static_cast<std::size_t>(bad->particle)].name << "'";
        else
          os << bad->kind << " particle " << bad->particle;
        os << " at (" << bad->x << " " << bad->y << " " << bad->z << ") has ";
        if (bad->reason == "cavitation")
          os << "p = " << bad->value << " Pa from the boundary condition (25)/(27), at or below the tensile "
             << "limit -rho0 cs^2/gamma = " << fluid().equationOfState().tensileLimit()
             << " Pa of the equation of state (4), which has no density there";
        else if (bad->reason == "NaN")
          os << "a NaN in its state";
        else if (bad->reason == "density")
          os << "|rho/rho0 - 1| = " << bad->value << " > maxDensityVariation " << control_.fluid.densityLimit;
        else
          os << "|u| = " << bad->value << " > cs = " << control_.fluid.cs;
        os << ". Nothing was written for this time; the last written time folder is intact. ";
        if (const auto mc = massCorrectionStability(control_); mc.warn())
          os << "The mass correction's Gamma (cs dt / delta0)^2 = " << num(mc.number, 3) << " is above "
             << num(mc.warnLimit, 3) << " (warned at the start): lower massCorrection/Gamma or deltaT (courantFactor).";
        else
          os << "Reduce deltaT (courantFactor), raise cs, or check the initial state.";
        throw core::Error(os.str());
      }
      const bool write = schedule.due(step, t);
      const bool stop = stopRequested != 0;
      if (write || stop)
        writeTime(t);
      const auto now = std::chrono::steady_clock::now();
      if (write || stop || now - lastReport > std::chrono::seconds(5)) {
        lastReport = now;
        const double elapsed = std::chrono::duration<double>(now - wallStart).count();
        const double eta = elapsed / static_cast<double>(step) * static_cast<double>(nSteps - step);
        const double rate =
            static_cast<double>(fluid().store().size()) * static_cast<double>(step) / (elapsed > 0 ? elapsed : 1e-300);
        log_.info("Step " + std::to_string(step) + "/" + std::to_string(nSteps) + "  time " + num(t) + "  dt " +
                  num(dt) + "  ETA " + num(eta, 3) + " s  " + num(rate, 3) + " particle-steps/s");
      }
      if (stop) {
        finishWrites();
        log_.info("Stop requested (signal): wrote time " + core::timeName(t, control_.timePrecision) +
                  "; continue with startFrom latestTime");
        reportProfile(step, std::chrono::steady_clock::now() - wallStart);
        return 0;
      }
    }
    finishWrites();
    reportProfile(nSteps, std::chrono::steady_clock::now() - wallStart);
    return 0;
  }

private:
  const sph::FluidSolver<Real>& fluid() const { return coupled_ ? coupled_->fluid() : *fluidOnly_; }
  std::optional<sph::FluidSolverInstability> checkStability()
  {
    return coupled_ ? coupled_->checkStability() : fluidOnly_->checkStability();
  }
  sph::FluidSolverDiagnostics diagnostics() { return coupled_ ? coupled_->diagnostics() : fluidOnly_->diagnostics(); }
  std::vector<parallel::StageTimer::Stage> profile() { return coupled_ ? coupled_->profile() : fluidOnly_->profile(); }

  // The bodies at the start: their settings in the log, the series files with their first row.
  void startBodies()
  {
    const std::vector<solids::BodyRecord> records = coupled_->records();
    const Eigen::Vector3d& g = coupled_->gravity();
    log_.info("Rigid bodies: " + std::to_string(records.size()) + ", gravity on them " + vec(g) + " m/s^2, (28) with " +
              (coupled_->buoyancyDensity() > 0 ? "rho_f = rho0 = " + num(coupled_->buoyancyDensity()) +
                                                     " kg/m^3 (the fluid feels no gravity)"
                                               : std::string("rho_f = 0 (the fluid's pressure carries the buoyancy: "
                                                             "constant/g applyToFluid yes)")));
    for (std::size_t b = 0; b < records.size(); ++b) {
      const solids::RigidBody& r = records[b].body;
      const solids::BodyLoads& l = records[b].loads;
      log_.info("Body " + std::to_string(b) + " '" + r.name + "': motion " + solids::motionName(r.motion) +
                ", density " + num(r.density) + " kg/m^3, volume " + num(r.volume) + " m^3, mass " + num(r.mass) +
                " kg, " + std::to_string(coupled_->surfaceCounts()[b]) + " surface particles");
      log_.info("  position " + vec(r.state.position) + " m, orientation (w x y z) (" + num(r.state.orientation.w()) +
                " " + num(r.state.orientation.x()) + " " + num(r.state.orientation.y()) + " " +
                num(r.state.orientation.z()) + "), velocity " + vec(r.state.velocity) + " m/s, angular velocity " +
                vec(r.state.angularVelocity) + " rad/s");
      log_.info("  inertia diagonal (body frame, about the centre) " + vec(r.inertiaBody.diagonal()) +
                " kg m^2; weight and buoyancy (28) " + vec(l.gravityForce) + " N; hydrodynamic force at the start " +
                vec(l.pressureForce + l.viscousForce) + " N");
      if (r.motion == solids::BodyMotion::prescribed)
        log_.info("  prescribed table of " + std::to_string(r.prescribed.times.size()) + " rows, t in [" +
                  num(r.prescribed.times.front()) + ", " + num(r.prescribed.times.back()) + "] s");
      const io::SolidsSeriesHeader h =
          solids::seriesHeader(records[b], control_.fluid.rho0, control_.fluid.nu, g);
      series_.emplace_back(caseDir_.root(), start_.name, h);
      series_.back().writeRow(solids::seriesRow(start_.value, records[b]));
    }
    log_.info("Bodies' time series in " + series_.front().path().parent_path().string());
    if (coupled_->hasContact()) {
      const solids::DemStepper& dem = coupled_->contactStepper();
      const double h = dem.substep();
      const double dt = control_.fluid.dt;
      log_.info("Contact (DEM): " + std::to_string(dem.scene().walls.size()) + " walls; " +
                (std::isfinite(h) ? "sub-step at most " + num(h) + " s, " +
                                        std::to_string(static_cast<long>(std::ceil(dt / h - 1e-9))) +
                                        " per fluid stage"
                                  : std::string("nothing can touch")));
      for (std::size_t b = 0; b < dem.scene().bodies.size(); ++b)
        log_.info("  body '" + dem.scene().bodies[b].name + "': contact shape " +
                  dem.scene().bodies[b].shape->describe());
      if (coupled_->restoreContact(caseDir_.timePath(start_.name)))
        log_.info("Contact state (tangential springs, the last two contact evaluations) from " +
                  solids::contactStatePath(caseDir_.timePath(start_.name)).string());
      contactLog_.emplace(caseDir_.root(), start_.name);
      contactLog_->writeRows(
          solids::contactLogRows(dem.scene(), coupled_->contactState(), start_.value));
      log_.info("Contact log in " + contactLog_->path().string());
    }
  }

  // The -profile table: per stage the time, the time per step and the share of the steps'
  // total; what is left of the wall time is writes, progress output and host work.
  void reportProfile(long long steps, std::chrono::steady_clock::duration wall)
  {
    if (control_.fluid.neighbourListSkin > 0)
      log_.info("Neighbour list built " + std::to_string(fluid().neighbourListBuilds()) + " times in " +
                std::to_string(steps) + " steps");
    if (!control_.fluid.profile || steps <= 0)
      return;
    const auto stages = profile();
    double total = 0;
    for (const auto& st : stages)
      total += st.seconds;
    const double wallS = std::chrono::duration<double>(wall).count();
    std::ostringstream os;
    os << "Profile over " << steps << " steps (" << fluid().store().size() << " particles; "
       << (fluid().exec().onDevice() ? "device time between CUDA events" : "host clock") << "):\n";
    char line[160];
    std::snprintf(line, sizeof line, "  %-30s %12s %12s %7s %8s\n", "stage", "total [s]", "per step [ms]", "share",
                  "entries");
    os << line;
    for (const auto& st : stages) {
      std::snprintf(line, sizeof line, "  %-30s %12.4f %12.4f %6.1f%% %8lld\n", st.name.c_str(), st.seconds,
                    1e3 * st.seconds / static_cast<double>(steps), total > 0 ? 100.0 * st.seconds / total : 0.0,
                    st.count);
      os << line;
    }
    std::snprintf(line, sizeof line, "  %-30s %12.4f %12.4f  (%.3g particle-steps/s)\n", "all stages", total,
                  1e3 * total / static_cast<double>(steps),
                  static_cast<double>(fluid().store().size()) * static_cast<double>(steps) / (total > 0 ? total : 1e-300));
    os << line;
    std::snprintf(line, sizeof line, "  %-30s %12.4f %12.4f\n", "wall time of the loop", wallS,
                  1e3 * wallS / static_cast<double>(steps));
    os << line;
    if (fluid().exec().onDevice()) {
      // What the solver holds on the device: the driver's figure after the first step less
      // the one before the solver was built (context and other processes cancel).
      const double held = static_cast<double>(memoryAfterFirstStep_) - static_cast<double>(memoryBeforeSolver_);
      std::snprintf(line, sizeof line, "  device memory of the solver: %.4g MiB, %.0f bytes per particle\n",
                    held / 1048576.0, held / static_cast<double>(fluid().store().size()));
      os << line;
    }
    log_.info(os.str());
  }

  // Writes time t: the particles' state (HostMirror::capture: on CUDA a device snapshot,
  // whose copy to the host runs on a second stream), the bodies' state and loads, the
  // contacts and the diagnostics are taken here, at the end of the step; the copy to the
  // host, the clouds, the commit of the time folder and the rows of the series files
  // follow on the write thread (writeInBackground yes: the next steps run meanwhile) or
  // here (no). Either way the files are the same; the log line "Wrote time" comes once the
  // folder is committed.
  void writeTime(double t)
  {
    const std::string name = core::timeName(t, control_.timePrecision);
    finishWrites();  // the previous write is done with the mirror before it takes this state
    mirror_->capture(fluid().store());
    // The next step sorts and builds its list as a run restarted from this time does.
    if (coupled_)
      coupled_->renewNeighbours();
    else
      fluidOnly_->renewNeighbours();
    auto writer = std::make_shared<core::TimeFolderWriter>(caseDir_, name);
    std::vector<solids::BodyRecord> bodies;
    std::vector<io::ContactLogRow> contacts;
    if (coupled_) {
      bodies = coupled_->records();
      solids::writeSolidsState(solids::solidsStatePath(writer->path()), bodies, name);
      if (coupled_->hasContact()) {
        solids::writeContactState(solids::contactStatePath(writer->path()), coupled_->contactStepper().scene(),
                                  coupled_->contactState(), name);
        contacts = solids::contactLogRows(coupled_->contactStepper().scene(), coupled_->contactState(), t);
      }
    }
    std::vector<io::SolidsSeriesRow> rows;
    for (const auto& b : bodies)
      rows.push_back(solids::seriesRow(t, b));
    const sph::FluidSolverDiagnostics d = diagnostics();
    const std::string line =
        "Wrote time " + name + ": kinetic energy " + num(d.kineticEnergy) + " J, max |u| " + num(d.maxSpeed) +
        " m/s, rho/rho0 in [" + num(d.minDensityRatio, 8) + ", " + num(d.maxDensityRatio, 8) + "] (mean " +
        num(d.meanDensityRatio, 8) + "), fallbacks B " +
        std::to_string(d.fallbacksB) + " Bhat " + std::to_string(d.fallbacksBhat) + " boundary " +
        std::to_string(d.boundaryFallbacks) +
        (d.coveredSymmetry >= 0 ? " (covered symmetry particles " + std::to_string(d.coveredSymmetry) + ")"
                                : std::string()) +
        ", guard interventions " + std::to_string(d.guardInterventions) +
        (coupled_ ? " (at bodies " + std::to_string(coupled_->bodyGuardInterventions()) + ")" : std::string()) +
        bodyLoads(bodies);
    std::ostringstream diag;
    diag << name << ' ' << num(d.kineticEnergy, 10) << ' ' << num(d.maxSpeed, 10) << ' ' << num(d.minDensityRatio, 10)
         << ' ' << num(d.maxDensityRatio, 10) << ' ' << d.fallbacksB << ' ' << d.fallbacksBhat << ' '
         << d.boundaryFallbacks << ' ' << d.guardInterventions << ' ' << num(d.meanDensityRatio, 10) << '\n';
    // The rest touches only the mirror, the host copies, the files and the series writers
    // (which only jobs use after the start): safe on the write thread, one job at a time.
    core::BackgroundTask::Job job = [this, writer, name, rows = std::move(rows), contacts = std::move(contacts),
                                     diagRow = diag.str(), line] {
      try {
        const Store<Real>& host = mirror_->host();
        particles::writeCloud(writer->path(), "fluid", particlesOfKind(host, true), particles::CloudLayout::fluid,
                              control_.writeFormat, name);
        particles::writeCloud(writer->path(), "boundary", particlesOfKind(host, false),
                              particles::CloudLayout::boundary, control_.writeFormat, name);
        writer->commit();
      } catch (const std::exception& e) {
        throw core::Error("time " + name + " was not written (the earlier time folders are as they were): " +
                          e.what());
      }
      for (std::size_t b = 0; b < rows.size(); ++b)
        series_[b].writeRow(rows[b]);
      if (contactLog_)
        contactLog_->writeRows(contacts);
      std::ofstream out(diagnosticsFile_, std::ios::app);
      out << diagRow;
      out.close();  // the row reaches the file (or the failure shows) before the check
      if (!out)
        throw core::Error("cannot append to " + diagnosticsFile_.string());
      return line;
    };
    if (!control_.writeInBackground) {
      log_.info(job());
      return;
    }
    std::optional<std::string> previous;
    writes_.start(std::move(job), &previous);
    if (previous)
      log_.info(*previous);
  }

  // The log line of a write that has finished (never waits).
  void reportFinishedWrite()
  {
    if (const auto line = writes_.collect())
      log_.info(*line);
  }
  // Waits for the write in progress: its folder is committed, its failure thrown.
  void finishWrites()
  {
    if (const auto line = writes_.wait())
      log_.info(*line);
  }

  // "; body 'ball' F_d (x y z) N, U (x y z) m/s" per body: the hydrodynamic force (31) of
  // the last step and the velocity.
  static std::string bodyLoads(const std::vector<solids::BodyRecord>& bodies)
  {
    std::string s;
    for (const auto& r : bodies)
      s += "; body '" + r.body.name + "' F_d " + vec(r.loads.pressureForce + r.loads.viscousForce) + " N, U " +
           vec(r.body.state.velocity) + " m/s";
    return s;
  }

  const core::CaseDirectory& caseDir_;
  const solve::SolveControl& control_;
  core::Log& log_;
  core::CaseDirectory::Time start_;
  std::unique_ptr<sph::FluidSolver<Real>> fluidOnly_;     // a case without bodies
  std::unique_ptr<solids::CoupledSolver<Real>> coupled_;  // a case with bodies
  std::vector<io::SolidsSeriesWriter> series_;            // per body, with bodies
  std::optional<io::ContactLogWriter> contactLog_;        // with contact
  std::filesystem::path diagnosticsFile_;
  std::size_t memoryBeforeSolver_ = 0;    // parallel::memoryInUse before the solver was built
  std::size_t memoryAfterFirstStep_ = 0;  // ... and after its first step (-profile)
  std::unique_ptr<particles::HostMirror<Real>> mirror_;  // the particles' state of a write
  // Last: destroyed first, so a write in progress finishes while the mirror and the series
  // writers it uses still exist (the destructor waits; an uncollected failure goes to stderr).
  core::BackgroundTask writes_;
};

int run(int argc, char* argv[])
{
  core::CommonOptions common;
  common.backend = true;
  common.threads = true;
  core::CommandLine cl("gcsphSolve",
                       "Gradient-corrected weakly compressible SPH: advances the particles of the case from the start "
                       "time of system/controlDict to endTime and writes time folders.",
                       common);
  core::po::options_description own("gcsphSolve options");
  own.add_options()("profile", "time every stage of the step on the back-end (device time on CUDA) and print a "
                               "table at the end: where a step's time goes");
  cl.addOptions(own);
  if (auto rc = cl.parseOrExit(argc, argv))
    return *rc;

  const core::CaseDirectory caseDir(cl.casePath());
  const solve::CaseDictionaries dicts = solve::CaseDictionaries::read(caseDir);
  solve::SolveControl control = solve::readSolveControl(dicts);
  control.fluid.profile = cl.given("profile");
  parallel::Exec exec;
  exec.backend = parallel::parseBackend(cl.backend().value_or(control.backend));

  if (cl.showBanner())
    std::cout << core::Banner::collect("gcsphSolve", caseDir.root(),
                                       std::string(parallel::backendName(exec.backend)) + ": " +
                                           parallel::describeDevice(exec.backend))
                     .str();
  core::Log log(std::cout);
  caseDir.removeStaleTemporaries();
  core::CaseDirectory::Time start;
  if (control.startFromLatest) {
    start = caseDir.latestTime();
  } else {
    const auto times = caseDir.selectTimes(core::timeName(control.startTime, 17));
    start = times.front();
  }
  log.settings("Settings of system/controlDict", dicts.controlDict.settingsUsed());
  log.settings("Settings of system/sphSchemes", dicts.sphSchemes.settingsUsed());
  log.settings("Settings of constant/transportProperties", dicts.transportProperties.settingsUsed());
  log.settings("Settings of constant/boundaryConditions", dicts.boundaryConditions.settingsUsed());
  log.settings("Settings of system/particleDict", dicts.particleDict.settingsUsed());
  if (dicts.g)
    log.settings("Settings of constant/g", dicts.g->settingsUsed());
  const std::optional<solve::SolidsControl> bodies = solve::readSolidsControl(caseDir, caseDir.timePath(start.name), control.domain);
  if (bodies)
    log.settings("Settings of constant/solidsDict", bodies->settings);
  log.info(std::string("deltaT ") + (control.autoDeltaT ? "auto, (24): " : "") + num(control.fluid.dt, 10) +
           " s; precision " + (control.doublePrecision ? "double" : "float") + "; back-end " +
           std::string(parallel::backendName(exec.backend)) + "; starting from time " + start.name);

  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  if (bodies && !std::filesystem::exists(caseDir.timePath(start.name) / "lagrangian" / "fluid")) {
    const int rc = solve::runPureDem(caseDir, control, start, *bodies, log, stopRequested); // DemRun.hpp
    log.info("End");
    return rc;
  }
  if (control.fluid.Gamma > 0) {
    const auto mc = massCorrectionStability(control);
    const std::string line = "mass correction (14): Gamma (cs dt / delta0)^2 = " + num(mc.number, 3) +
                             ", stable on a regular lattice up to " + num(mc.latticeLimit, 3);
    if (!mc.warn())
      log.info(line);
    else
      log.warning(line + "; above " + num(mc.warnLimit, 3) + " (0.6 of it) the cavity's corner particles went " +
                  "unstable within tens to hundreds of steps (libraries/sph/MassCorrectionStability.hpp, " +
                  "tests/stability/RESULTS.md): lower massCorrection/Gamma in system/sphSchemes or deltaT (courantFactor)");
  }
  const int rc = control.doublePrecision ? Run<double>(caseDir, control, exec, start, bodies, log).loop()
                                         : Run<float>(caseDir, control, exec, start, bodies, log).loop();
  log.info("End");
  return rc;
}

} // namespace

int main(int argc, char* argv[])
{
  return core::runMain(argc, argv, run);
}
