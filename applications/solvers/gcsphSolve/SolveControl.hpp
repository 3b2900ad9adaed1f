#pragma once
// SolveControl: every setting gcsphSolve uses, read from the case dictionaries with their
// documented defaults (each recorded by the Dictionary for the settings table of the log).
//
// system/controlDict
//   startFrom        startTime | latestTime          (default startTime)
//   startTime        time to start from              (default 0)
//   endTime          time to stop at                 (required)
//   deltaT           auto | value [s]; auto: (24)     (default auto)
//   writeControl     timeStep | runTime              (default timeStep)
//   writeInterval    steps or seconds                (required)
//   writeFormat      ascii | binary                  (default ascii)
//   timePrecision    digits of time names            (default 6)
//   writeInBackground yes | no: time folders written on a host thread while the run
//                    goes on (core/BackgroundTask.hpp); no: the step waits  (default yes)
//   precision        float | double                  (default double)
//   backend          cpu | cuda | auto (-backend overrides)  (default auto)
//   writeVTK         yes | no: read by the Allrun scripts (gcsphToVTK), not by the solver
//   maxDensityVariation  instability stop on |rho/rho0 - 1|  (default 0.1)
// system/sphSchemes
//   kernel quintic; support R/delta0 (3); gradientCorrection yes (the solver has only the
//   gradient-corrected scheme: "no" is an error); laplacianCorrection yes | no (yes; no:
//   Bhat = I, sph/CorrectionSettings.hpp); massCorrection { Gamma (1) }
//   shifting { beta (0.01) }; courantFactor (0.1); expectedMaxSpeed [m/s] (required with
//   deltaT auto); minEigenRatioB (1e-3), minPivotRatioBhat (1e-5): correction fallbacks
//   velocityDerivatives, neighbourCellsPerSupport, neighbourList (auto | rows | slices),
//   specialisedKernels: speed choices, the same result (sph/FluidSolverSettings.hpp);
//   neighbourListSkin (0, in delta0; 0 to 1): the list kept over steps, the same result to
//   round-off without shifting (with it, shifting sees the pairs at the moved positions);
//   correctionTensors (perStage | perStep): B, Bhat and V at every stage of (20)-(22) or
//   once per step, a choice of speed that changes the result by O(dt)
// constant/transportProperties: rho0, nu, cs (required), gamma (7)
// constant/g (optional): g (x y z) [m/s^2] (required in the file), applyToFluid (no): the
//   body force on the fluid of (13) and (25) is g only with applyToFluid yes
// system/particleDict: delta0, domain (with constant/boundaryConditions: the box faces)
#include "core/CaseDirectory.hpp"
#include "core/Dictionary.hpp"
#include "core/FieldIO.hpp"
#include "geometry/BoxDomain.hpp"
#include "sph/FluidSolverSettings.hpp"

#include <optional>
#include <string>

namespace gcsph::solve {

enum class WriteControl { timeStep, runTime };

struct SolveControl {
  bool startFromLatest = false;
  double startTime = 0;
  double endTime = 0;
  bool autoDeltaT = true;
  WriteControl writeControl = WriteControl::timeStep;
  double writeInterval = 0;
  core::WriteFormat writeFormat = core::WriteFormat::ascii;
  int timePrecision = 6;
  bool writeInBackground = true;
  bool doublePrecision = true;
  std::string backend = "auto";
  geometry::BoxDomain domain{};
  sph::FluidSolverSettings fluid{};
};

struct CaseDictionaries {
  core::Dictionary controlDict, sphSchemes, transportProperties, boundaryConditions, particleDict;
  std::optional<core::Dictionary> g; // constant/g, when the case has one
  static CaseDictionaries read(const core::CaseDirectory& caseDir);
};

// Reads and checks every setting (unknown keys and bad values are FatalIOErrors naming
// the file, line and keyword).
SolveControl readSolveControl(const CaseDictionaries& d);

// The steps of deltaT from `start` to endTime (0 when start is at or after it).
long long stepsToEnd(const SolveControl& c, double start);

// When a run writes: every writeInterval steps (writeControl timeStep) or at the first step
// at or past each multiple of writeInterval from the start (runTime), and at the last step.
class WriteSchedule {
public:
  WriteSchedule(const SolveControl& c, double start, long long steps);
  // Whether step `step` (1-based; its end time t) writes.
  bool due(long long step, double t);

private:
  long long stepsPerWrite_ = 0; // timeStep; 0 for runTime
  double interval_ = 0, next_ = 0, dt_ = 0;
  long long last_ = 0;
};

} // namespace gcsph::solve
