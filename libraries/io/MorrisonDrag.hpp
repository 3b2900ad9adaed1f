#pragma once
// Morrison's correlation for the drag coefficient of a sphere in an unbounded fluid, the
// paper's (38) (its reference [46], F. A. Morrison, "Data correlation for drag coefficient
// for sphere", 2013), valid from creeping flow to Re_D = 10^6:
//   C_D = 24/Re + 2.6 (Re/5) / (1 + (Re/5)^1.52)
//       + 0.411 (Re/2.63e5)^-7.94 / (1 + (Re/2.63e5)^-8)
//       + 0.25 (Re/1e6) / (1 + Re/1e6).
// The paper uses it with the force balance (37) for the terminal velocity of its spheres
// (section 4.2); gcsphDrag prints it beside a body's measured C_D for reference (for a
// shape other than a sphere it is only a scale).
#include "core/Error.hpp"

#include <cmath>
#include <string>

namespace gcsph::io {

// (38) at Reynolds number `re` (> 0 and finite; a core::Error otherwise).
inline double morrisonSphereDrag(double re)
{
  if (!(std::isfinite(re) && re > 0))
    throw core::Error("Morrison's drag correlation (38) needs a positive Reynolds number, found " + std::to_string(re));
  const double a = re / 5.0;
  const double b = re / 2.63e5;
  const double c = re / 1.0e6;
  // The third term times b^8 / b^8: b^0.06 / (b^8 + 1) does not overflow at small Re, where
  // b^-7.94 and b^-8 would (both infinite below Re ~ 1e-33: inf / inf).
  return 24.0 / re + 2.6 * a / (1.0 + std::pow(a, 1.52)) + 0.411 * std::pow(b, 0.06) / (std::pow(b, 8.0) + 1.0) +
         0.25 * c / (1.0 + c);
}

} // namespace gcsph::io
