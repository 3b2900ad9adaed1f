#pragma once
// What the fluid solver reports per write (NUMERICS.md, "Diagnostics that must exist").
#include "parallel/Index.hpp"

#include <string>

namespace gcsph::sph {

struct FluidSolverDiagnostics {
  double kineticEnergy = 0;         // sum over fluid of m |u|^2 / 2 [J]
  double maxSpeed = 0;              // max |u| over fluid [m/s]
  double minDensityRatio = 1;       // min rho / rho0 over fluid
  double maxDensityRatio = 1;       // max rho / rho0 over fluid
  // The fluid's mean density over rho0, sum m / (rho0 sum m / rho): its volume at rest over
  // its volume now. In a closed box it stays 1 only if the discrete continuity keeps the
  // volumes' sum (it does not exactly: tests/stability/RESULTS.md, the cavity's drift).
  double meanDensityRatio = 1;
  Index fallbacksB = 0;             // B fallbacks of the last correction pass (10)
  Index fallbacksBhat = 0;          // Bhat fallbacks of the last correction pass (11)
  Index boundaryFallbacks = 0;      // boundary particles whose (25)/(27) denominator fell back, last stage
  Index coveredSymmetry = -1;       // symmetry particles a body covers, this step (-1: not tracked, no bodies)
  long long guardInterventions = 0; // since the solver was made
};

// A failed stability check: which particle, why, where.
struct FluidSolverInstability {
  std::string reason;      // "NaN", "density", "speed" (fluid); "cavitation" (boundary)
  std::string kind = "fluid"; // "fluid" or "boundary": the particle named
  Index particle = -1;     // index in the store at the time of the check
  double value = 0;        // the offending |rho/rho0 - 1|, |u| or boundary p [Pa]
  double x = 0, y = 0, z = 0;
};

} // namespace gcsph::sph
