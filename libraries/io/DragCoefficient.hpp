#pragma once
// The drag of a settling body over its terminal window (gcsphDrag), from its time series
// (SolidsSeries.hpp):
//   U_t  = time mean over the window of the settling speed s = u . e_s, where e_s is the
//          direction the net weight (28) pulls: g/|g| for a body heavier than the fluid,
//          -g/|g| for a lighter one (it rises);
//   F_D  = -<F_p + F_v> . e_u, the time mean of the hydrodynamic force (31) (pressure plus
//          viscous) along the direction opposite the motion, e_u = <u>/|<u>| over the window;
//   Re   = U_t l_c / nu;
//   C_D  = F_D / (1/2 rho_f A_p U_t^2)                         (36)
//   C_D' = 2 |rho_s - rho_f| V_s |g| / (rho_f A_p U_t^2)       from the force balance (37)
//   residual = (C_D - C_D') / C_D': zero when the measured drag holds the net weight, i.e.
//          the body really moves at constant speed and nothing else (contact) acts;
//   C_D of Morrison's sphere correlation (38) at Re, for reference.
// Time means by the trapezoidal rule (TerminalWindow.hpp, timeMean).
#include "core/FieldIO.hpp"
#include "io/SolidsSeries.hpp"
#include "io/TerminalWindow.hpp"

#include <vector>

namespace gcsph::io {

struct DragResult {
  double terminalVelocity = 0;              // U_t
  double reynolds = 0;                      // Re
  double dragForce = 0;                     // F_D
  double pressureDrag = 0;                  // the pressure part of F_D
  double viscousDrag = 0;                   // the viscous part
  double dragCoefficient = 0;               // (36)
  double balanceDragCoefficient = 0;        // (37)
  double balanceResidual = 0;               // (C_D(36) - C_D(37)) / C_D(37)
  double morrisonDragCoefficient = 0;       // (38) at Re
  double contactForce = 0;                  // |<F_c>| over the window
  double driftAngle = 0;                    // degrees between e_u and e_s
  core::Vector motionDirection = {0, 0, 0}; // e_u
};

// e_s of the header. Throws a core::Error naming the body when gravity is zero or the body
// is as dense as the fluid (no settling direction).
core::Vector settlingDirection(const SolidsSeriesHeader& header);

// s_i = u_i . e for every row.
std::vector<double> settlingSpeeds(const SolidsSeries& series, const core::Vector& direction);

// The drag over `window` (rows of `series`) with the given l_c and A_p (> 0; a core::Error
// naming the body otherwise, and when the body does not move in the window).
DragResult dragOverWindow(const SolidsSeries& series, const TerminalWindow& window, double characteristicLength,
                          double projectedArea);

} // namespace gcsph::io
