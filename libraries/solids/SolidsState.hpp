#pragma once
// <time>/solids: the state of every rigid body at one time (DESIGN.md, Case directory: so
// that `startFrom latestTime` restarts exactly). An OpenFOAM dictionary, one sub-dictionary
// per body in bodyId order:
//
//   bodies
//   {
//       sphere
//       {
//           motion          free;                  // free | fixed | prescribed
//           density         1250;                  // kg/m^3
//           volume          8.1812309240537e-09;   // m^3, exact (geometry::MassProperties)
//           mass            1.0226538655067e-05;   // kg, density * volume
//           inertia         (Ixx Ixy Ixz Iyx Iyy Iyz Izx Izy Izz);  // kg m^2, body frame, about the centre
//           position        (x y z);               // world, centre of mass
//           orientation     (w x y z);             // unit quaternion, body -> world
//           velocity        (vx vy vz);            // world
//           angularVelocity (wx wy wz);            // world
//           projectedArea   4.908738521234e-06;    // A_p of (36), m^2
//           characteristicLength 0.0025;           // m
//           pressureForce   (0 0 0);               // BodyLoads, world frame (zero at time 0)
//           viscousForce    (0 0 0);
//           contactForce    (0 0 0);
//           gravityForce    (0 0 0);               // (m_s - rho_f V_s) g, (28)
//           pressureMoment  (0 0 0);               // about the centre of mass
//           viscousMoment   (0 0 0);
//           contactMoment   (0 0 0);
//           prescribedMotion                       // prescribed bodies only (PrescribedTable.hpp)
//           {
//               times           (0 1);
//               velocity        ((0 0 0) (0 -0.01 0));
//               angularVelocity ((0 0 0) (0 0 0));
//           }
//       }
//   }
//
// Numbers are written in the shortest form that reads back to the same double
// (std::to_chars; at most 17 significant digits), so a file written and read again holds
// bitwise the values written: a restart from it continues bitwise.
//
// The reader checks every entry and throws core::FatalIOError naming the file, the line
// and the body: unknown keys (did-you-mean), missing keys, wrong types, a non-positive
// density, volume, mass, projected area or characteristic length, a mass other than
// density * volume (relative 1e-12), an inertia that is not symmetric (relative 1e-12) and
// positive definite, a quaternion whose norm is off 1 by more than 1e-9 (one off by less
// than 1e-15, round-off of a normalised quaternion, is kept as written so that restarts
// stay bitwise; in between it is renormalised), a prescribed table that is empty, of
// columns of different lengths or not increasing in time, a prescribed body without its
// prescribedMotion, a prescribedMotion on another body.
#include "solids/RigidBody.hpp"

#include <filesystem>
#include <string_view>
#include <vector>

namespace gcsph::solids {

// What <time>/solids holds of one body.
struct BodyRecord {
  RigidBody body;
  BodyLoads loads;
  double projectedArea = 0.0;         // A_p of (36), m^2
  double characteristicLength = 0.0;  // m
};

// <timeDir>/solids.
std::filesystem::path solidsStatePath(const std::filesystem::path& timeDir);

// Writes `file` (to a temporary name, then renamed: never half a file). `timeName` goes
// into the header's location. core::Error if a value is not finite or the file cannot be
// written.
void writeSolidsState(const std::filesystem::path& file, const std::vector<BodyRecord>& bodies,
                      std::string_view timeName);

// Reads and checks `file` (see above); core::Error when it does not exist.
std::vector<BodyRecord> readSolidsState(const std::filesystem::path& file);

}  // namespace gcsph::solids
