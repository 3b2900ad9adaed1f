#pragma once
// Rigid-body motion (NUMERICS.md "Solids (2.6)", (28), (34)-(35)) integrated by the fluid's
// two-stage predictor-corrector (20)-(23), host side, in double.
//
//   (34) m dv/dt = F_s + F_d + F_c,  F_s = (m - rho_f V) g (28)   [world frame]
//   (35) I dW/dt = M - W x (I W)                                   [BODY frame, W = R^T w]
//   dq/dt = q (0, W) / 2                                           [q: body -> world, unit]
//
// Why predict + correct (and not one advance taking both stages' loads): the loads of the
// second stage are measured on the fluid that the first stage's body velocity has driven, so
// the body must hand its stage velocity to the surface particles (33) between the stages.
// The split mirrors the fluid's PredictorStage / CorrectorStage exactly (PredictorCorrector.hpp):
//
//   predictBody  (20): f*  = f^n + dt F(f^n)           with the loads L^n of stage 1
//   correctBody  (21): f** = f^n + dt F(f*)            with the loads L*  of stage 2
//                (22): f^{n+1} = (f* + f**) / 2
//   positions    (23): once per step, after (22):
//                      x^{n+1} = x^n + dt (v^n + v^{n+1}) / 2,
//                      q^{n+1} = q^n exp(dt (W^n + W^{n+1}) / 2), renormalised.
// f = (v, W): the velocity (world) and the angular velocity in the BODY frame, where (35) has
// the constant inertia I. During the step the body stays where it was (x^n, q^n), as the
// fluid's particles do (one neighbour list serves both stages), so a stage state differs from
// the step's start only in its velocities (its world angular velocity is R^n W*).
// The position uses the trapezoid of v^n and v^{n+1} rather than (23)'s dt v^{n+1}: that is
// exact for a constant force (a free fall follows its parabola to round-off) and keeps the
// body second-order accurate; the orientation uses the exponential map of the rotation
// (exact for a constant angular velocity) with the mean of W^n and W^{n+1}, second order by
// the first Magnus term. Heun (20)-(22) on (v, W) is second order, so the body is too.
//
// A free body with a planeNormal (solidsDict planarMotion) takes the constrained rates of
// PlanarConstraint.hpp in (34)-(35): the force in the plane, the angular acceleration along
// the normal; its velocities then stay in the plane and along the normal.
//
// Fixed bodies never move: their state keeps its position and orientation, its velocities
// are zero, whatever the loads. Prescribed bodies take v and w (world) from their table at
// the stage's time (predictBody: t + dt, the time f* estimates; correctBody: t + dt), and
// integrate x and q from them exactly over the table's piecewise linear velocity (for q
// exactly when the axis of w is constant in the step: q^{n+1} = exp(int w dt) q^n).
//
// Accelerations for the surface particles of (25) (a_b + alpha_b x r + w x (w x r)), world
// frame, returned with each stage: free bodies the latest rate that is known when the stage
// runs (predictBody: F(f^n); correctBody: F(f*), for the next step's first stage, whose (25)
// is evaluated before its loads exist); prescribed bodies the table's slope at t + dt;
// fixed bodies zero.
#include "solids/RigidBody.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gcsph::solids {

// Linear and angular acceleration of a body, world frame.
struct BodyAcceleration {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
};

// A body's state at a stage and the acceleration its surface particles carry in (25).
struct BodyStage {
  RigidBodyState state;
  BodyAcceleration acceleration;
};

// Weight plus buoyancy (28): F_s = (m - rho_f V) g, g applied to solids only. The buoyancy
// term stands for the hydrostatic pressure the fluid does not carry (no gravity on the fluid,
// the paper's cases); where the fluid does feel g (constant/g applyToFluid yes) its pressure
// already holds the buoyancy, and the solid's share is the weight alone: pass fluidDensity 0.
Eigen::Vector3d weightAndBuoyancy(const RigidBody& body, double fluidDensity, const Eigen::Vector3d& g);

// The rates of (34)-(35) at `state` under `loads` (loads.force(), loads.moment() about the
// centre, world frame), as world-frame accelerations: a = F / m, alpha = R I^{-1} (R^T M -
// W x (I W)) (d w / dt = R dW/dt: the rotation of the frame adds w x w = 0). Prescribed: the
// table's slope at t (prescribedRateAt); fixed: zero. Throws core::Error naming the body for
// a free body without positive mass or with an inertia tensor that is not symmetric positive
// definite, or a state whose orientation is not a unit quaternion (|q| off 1 by more than 1e-6;
// every state this file returns is renormalised).
BodyAcceleration bodyAcceleration(const RigidBody& body, const RigidBodyState& state, const BodyLoads& loads, double t);

// (20): the stage state f* of body.state = f^n at time t under the first stage's loads.
// Throws core::Error (naming the body) for dt not positive and finite, and as bodyAcceleration.
BodyStage predictBody(const RigidBody& body, const BodyLoads& loads, double t, double dt);

// (21)-(23): the state at t + dt from body.state = f^n (unchanged since predictBody), the
// predicted stage and the second stage's loads. Same errors as predictBody.
BodyStage correctBody(const RigidBody& body, const BodyStage& predicted, const BodyLoads& loads, double t, double dt);

// The unit quaternion of the rotation by the rotation vector phi (angle |phi| about
// phi / |phi|): (cos(|phi|/2), sin(|phi|/2) phi/|phi|), the exponential map; identity for 0.
Eigen::Quaterniond rotationQuaternion(const Eigen::Vector3d& phi);

}  // namespace gcsph::solids
