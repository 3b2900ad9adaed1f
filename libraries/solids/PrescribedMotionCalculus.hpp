#pragma once
// The time derivative and the time integral of a prescribed motion (RigidBody.hpp,
// PrescribedMotion: velocity and angular velocity piecewise linear in time, constant beyond
// the table's ends): what a prescribed body needs for the surface acceleration of (25) and
// for its position and orientation.
#include "solids/RigidBody.hpp"

#include <string>

namespace gcsph::solids {

// d/dt of the prescribed velocity and angular velocity at t: the slope of the table's row
// interval [t_k, t_{k+1}) that holds t (right-continuous at the rows), 0 before the first row,
// at and after the last. Throws core::Error naming `body` for a bad table (prescribedAt).
PrescribedVelocity prescribedRateAt(const PrescribedMotion& motion, double t, const std::string& body);

// The integrals of the velocity and of the angular velocity over [t0, t1] (t0 <= t1),
// exact for the piecewise linear table (trapezoids between t0, the rows inside and t1).
// Throws core::Error naming `body` for a bad table or t1 < t0.
PrescribedVelocity prescribedIntegral(const PrescribedMotion& motion, double t0, double t1, const std::string& body);

}  // namespace gcsph::solids
