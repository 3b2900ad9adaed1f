#pragma once
// The time step (24): dt = s min( delta / (cs + |u|_max), delta^2 / nu ),
// with s the courant factor in (0, 1) (paper: 0.1-0.2), delta the smallest particle
// spacing (delta0), cs the speed of sound and |u|_max the EXPECTED maximum speed of the
// case (system/sphSchemes expectedMaxSpeed): evaluated once and then fixed
// (NUMERICS.md, "Time integration"; an adaptive step is never the silent default).
#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gcsph::sph {

struct TimeStepInputs {
  double delta = 0;            // smallest spacing [m]
  double cs = 0;               // speed of sound [m/s]
  double nu = 0;               // kinematic viscosity [m^2/s]; 0: no viscous limit
  double courantFactor = 0.1;  // s of (24)
  double expectedMaxSpeed = 0; // |u|_max [m/s]
};

// Throws core::Error naming the offending input when one is out of range.
inline double timeStep(const TimeStepInputs& in)
{
  const auto fail = [](const char* what, double v, const char* need) {
    std::ostringstream os;
    os << "time step (24): " << what << " = " << v << " " << need;
    throw core::Error(os.str());
  };
  if (!(in.delta > 0) || !std::isfinite(in.delta))
    fail("delta0", in.delta, "must be positive");
  if (!(in.cs > 0) || !std::isfinite(in.cs))
    fail("cs", in.cs, "must be positive");
  if (!(in.nu >= 0) || !std::isfinite(in.nu))
    fail("nu", in.nu, "must not be negative");
  if (!(in.courantFactor > 0 && in.courantFactor < 1))
    fail("courantFactor", in.courantFactor, "must lie in (0, 1)");
  if (!(in.expectedMaxSpeed >= 0) || !std::isfinite(in.expectedMaxSpeed))
    fail("expectedMaxSpeed", in.expectedMaxSpeed, "must not be negative");
  double limit = in.delta / (in.cs + in.expectedMaxSpeed);
  if (in.nu > 0)
    limit = std::min(limit, in.delta * in.delta / in.nu);
  return in.courantFactor * limit;
}

} // namespace gcsph::sph
