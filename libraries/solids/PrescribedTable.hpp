#pragma once
// The dictionary form of a prescribed motion (RigidBody.hpp, PrescribedMotion), in columns:
//
//   times           (0 0.5 1);                       // s, strictly increasing
//   velocity        ((0 0 0) (0 -0.01 0) (0 -0.01 0));  // m/s, world frame, one per time
//   angularVelocity ((0 0 0) (0 0 0) (0 0 0));       // rad/s, world frame, one per time
//
// as in constant/solidsDict's `motion { type prescribed; ... }` and <time>/solids'
// `prescribedMotion { ... }`. (Rows (t (vx vy vz) (wx wy wz)) cannot be written: the
// dictionary syntax reads a number before a list as the list's length.)
#include "core/Dictionary.hpp"
#include "solids/RigidBody.hpp"

#include <string>

namespace gcsph::solids {

// Reads the three columns of `d` (other keys are the caller's to check). Throws
// core::FatalIOError naming the file, the line, the key and the body: a missing column,
// columns of different lengths, no rows, times not strictly increasing.
PrescribedMotion readPrescribedMotion(const core::Dictionary& d, const std::string& body);

// Sets the three columns in `d` (numbers in their shortest exact form). core::Error naming
// the body if a value is not finite or the columns differ in length.
void writePrescribedMotion(core::Dictionary& d, const PrescribedMotion& motion, const std::string& body);

}  // namespace gcsph::solids
