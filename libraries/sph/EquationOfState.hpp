#pragma once
// The equation of state (4) and its inverse (NUMERICS.md, "Governing equations"):
//   p   = rho0 cs^2 / gamma ((rho / rho0)^gamma - 1),
//   rho = rho0 (1 + gamma p / (rho0 cs^2))^(1 / gamma),
// and d rho / d p = (rho0 / rho)^(gamma - 1) / cs^2, the factor of the shifting correction
// (19). Fluid particles get p from rho; boundary particles get p from (25) or (27) and
// rho from the inverse (NUMERICS.md 2.5). Plain value, usable in GCSPH_HD kernels.
#include "parallel/Macros.hpp"

#include <cmath>

namespace gcsph::sph {

template <class Real> struct EquationOfState {
  Real rho0 = Real(1000); // reference density [kg/m^3]
  Real cs = Real(10);     // numerical speed of sound [m/s]
  Real gamma = Real(7);   // exponent

  GCSPH_HD Real pressure(Real rho) const { return rho0 * cs * cs / gamma * (std::pow(rho / rho0, gamma) - Real(1)); }
  // The tensile limit -rho0 cs^2 / gamma: the pressure of rho = 0.
  GCSPH_HD Real tensileLimit() const { return -rho0 * cs * cs / gamma; }
  // The inverse of pressure(). A pressure below tensileLimit() (where the base of the power
  // turns negative) has no density: it is clamped to the limit (rho -> 0) rather than
  // giving NaN; the instability check (FluidSolver::checkStability) then stops the run.
  GCSPH_HD Real density(Real p) const
  {
    const Real base = Real(1) + gamma * p / (rho0 * cs * cs);
    return rho0 * std::pow(base > Real(0) ? base : Real(0), Real(1) / gamma);
  }
  // d rho / d p at density rho (19).
  GCSPH_HD Real densityPerPressure(Real rho) const { return std::pow(rho0 / rho, gamma - Real(1)) / (cs * cs); }
};

} // namespace gcsph::sph
