#pragma once
// One rigid body as the solver and the tools see it (NUMERICS.md "Solids (2.6)"): what it
// is (mass properties, motion mode) and where it is (state). Host data in double: a few
// numbers per body; the particle kernels get the per-body values they need as plain
// arrays (SolidSurfaceKinematics, BodyLoads).
//
// Frames. The body frame has its origin at the centre of mass and the axes of the shape's
// own coordinates (geometry::Shape) as built in constant/solidsDict; the orientation q maps
// body-frame vectors to world vectors, x = position + q * X. Surface particles keep their
// body-frame position X and normal N (fields of the boundary cloud), so their world
// position and normal never drift.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace gcsph::solids {

// free: (34)-(35) with every load; fixed: never moves, loads measured; prescribed: moves
// with a given velocity and angular velocity (PrescribedMotion), loads measured.
enum class BodyMotion { free, fixed, prescribed };

// Prescribed velocity and angular velocity (world frame) as functions of time: piecewise
// linear in a table of (time, value) rows, held constant beyond its ends; one row is a
// constant.
struct PrescribedMotion {
  std::vector<double> times;
  std::vector<Eigen::Vector3d> velocity;
  std::vector<Eigen::Vector3d> angularVelocity;
};

// Where a body is and how it moves, world frame (angular velocity included).
struct RigidBodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centre of mass
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world, unit
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
};

// The loads on a body, world frame, moments about its centre of mass: hydrodynamic (31)-(32)
// split into pressure and viscous parts, contact (issue 6) and weight plus buoyancy (28).
struct BodyLoads {
  Eigen::Vector3d pressureForce = Eigen::Vector3d::Zero();
  Eigen::Vector3d viscousForce = Eigen::Vector3d::Zero();
  Eigen::Vector3d contactForce = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravityForce = Eigen::Vector3d::Zero();  // (m_s - rho_f V_s) g, (28)
  Eigen::Vector3d pressureMoment = Eigen::Vector3d::Zero();
  Eigen::Vector3d viscousMoment = Eigen::Vector3d::Zero();
  Eigen::Vector3d contactMoment = Eigen::Vector3d::Zero();
  Eigen::Vector3d force() const { return pressureForce + viscousForce + contactForce + gravityForce; }
  Eigen::Vector3d moment() const { return pressureMoment + viscousMoment + contactMoment; }
};

struct RigidBody {
  std::string name;
  BodyMotion motion = BodyMotion::free;
  PrescribedMotion prescribed;               // used when motion == prescribed
  double density = 0.0;                      // kg/m^3
  double volume = 0.0;                       // m^3, exact (geometry::MassProperties)
  double mass = 0.0;                         // density * volume
  Eigen::Matrix3d inertiaBody = Eigen::Matrix3d::Zero();  // about the centre, body frame
  // Free bodies: zero, or the unit normal of the plane the body moves in (it turns about it
  // only; solidsDict planarMotion, PlanarConstraint.hpp).
  Eigen::Vector3d planeNormal = Eigen::Vector3d::Zero();
  RigidBodyState state;
};

}  // namespace gcsph::solids

namespace gcsph::solids {

// The prescribed velocity and angular velocity at time t: linear between the table's rows,
// constant beyond its ends. Throws core::Error naming `body` when the table is empty, its
// columns differ in length, or its times do not strictly increase.
struct PrescribedVelocity {
  Eigen::Vector3d velocity;
  Eigen::Vector3d angularVelocity;
};
PrescribedVelocity prescribedAt(const PrescribedMotion& motion, double t, const std::string& body);

// "free", "fixed", "prescribed"; and back (throws core::Error listing the choices).
std::string motionName(BodyMotion m);
BodyMotion motionFromName(const std::string& name);

}  // namespace gcsph::solids
