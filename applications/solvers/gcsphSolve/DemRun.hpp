#pragma once
// Pure DEM (issue 6: "a scene with bodies and no fluid runs"): gcsphSolve on a case whose
// start time has bodies (<start>/solids, from gcsphMeshSolids) and no fluid cloud (no
// gcsphFillFluid), with a `contact` block in constant/solidsDict. The bodies move under
// their weight m g (constant/solidsDict's gravity; no fluid, so no buoyancy) and contact
// (solids::DemStepper: sub-steps of t_c / 20 inside each deltaT of system/controlDict),
// and the run writes what a coupled run writes of them: <time>/solids in each time folder
// (written and renamed atomically, TimeFolderWriter), postProcessing/solids/<startTime>/
// <body>.dat (loads: contact and weight; pressure and viscous zero), the contact log
// and <time>/contacts. Restart: startFrom latestTime continues from <time>/solids and
// <time>/contacts (the contact springs and last contact loads, solids/ContactState.hpp).
// SIGINT/SIGTERM finish the step, write it and stop.
#include "SolidsControl.hpp"
#include "SolveControl.hpp"
#include "core/CaseDirectory.hpp"
#include "core/Log.hpp"

#include <csignal>

namespace gcsph::solve {

// Runs to endTime; returns the exit code. `stop` is the signal flag. Throws core::Error when
// the bodies have no contact block (a case without fluid must be a DEM scene), and what
// the DEM stepper and the writers throw.
int runPureDem(const core::CaseDirectory& caseDir, const SolveControl& control, const core::CaseDirectory::Time& start,
               const SolidsControl& bodies, core::Log& log, const volatile std::sig_atomic_t& stop);

} // namespace gcsph::solve
