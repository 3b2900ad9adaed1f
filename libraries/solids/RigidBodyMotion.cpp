#include "solids/RigidBodyMotion.hpp"

#include "core/Error.hpp"
#include "solids/PlanarConstraint.hpp"
#include "solids/PrescribedMotionCalculus.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <string>

namespace gcsph::solids {

namespace {

[[noreturn]] void fail(const RigidBody& body, const std::string& what)
{
  throw core::Error("body '" + body.name + "': " + what);
}

void checkStep(const RigidBody& body, double t, double dt)
{
  if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(t))
    fail(body, "cannot advance from t = " + std::to_string(t) + " by dt = " + std::to_string(dt));
}

void checkOrientation(const RigidBody& body, const RigidBodyState& s)
{
  const double norm = s.orientation.norm();
  if (!(std::abs(norm - 1.0) <= 1e-6))
    fail(body, "the orientation quaternion has norm " + std::to_string(norm) + ", not 1");
}

// The free body's inertia, checked (symmetric positive definite) and factorised.
struct FreeBody {
  double mass;
  Eigen::Matrix3d inertia;
  Eigen::LLT<Eigen::Matrix3d> llt;
};

FreeBody freeBody(const RigidBody& body)
{
  if (!(body.mass > 0.0) || !std::isfinite(body.mass))
    fail(body, "a free body needs a positive, finite mass (got " + std::to_string(body.mass) + ")");
  const Eigen::Matrix3d& i = body.inertiaBody;
  if (!i.allFinite() || (i - i.transpose()).cwiseAbs().maxCoeff() > 1e-12 * i.cwiseAbs().maxCoeff())
    fail(body, "the inertia tensor must be finite and symmetric");
  FreeBody f{body.mass, i, Eigen::LLT<Eigen::Matrix3d>(i)};
  if (f.llt.info() != Eigen::Success || !(i.diagonal().minCoeff() > 0.0))
    fail(body, "the inertia tensor is not positive definite");
  return f;
}

// dW/dt of (35) in the body frame, for the world moment m and body-frame W, orientation R;
// for a planar body about the plane's normal only (PlanarConstraint.hpp).
Eigen::Vector3d angularRate(const FreeBody& f, const Eigen::Matrix3d& r, const Eigen::Vector3d& w,
                            const Eigen::Vector3d& moment, const Eigen::Vector3d& planeNormal)
{
  if (isPlanar(planeNormal))
    return r.transpose() * planarAngularAcceleration(planeNormal, r, f.inertia, moment);
  return f.llt.solve(r.transpose() * moment - w.cross(f.inertia * w));
}

RigidBodyState normalised(RigidBodyState s)
{
  s.orientation.normalize();
  return s;
}

BodyStage fixedStage(const RigidBody& body)
{
  BodyStage s;
  s.state = normalised(body.state);
  s.state.velocity.setZero();
  s.state.angularVelocity.setZero();
  return s;
}

BodyAcceleration prescribedAcceleration(const RigidBody& body, double t)
{
  const PrescribedVelocity rate = prescribedRateAt(body.prescribed, t, body.name);
  return {rate.velocity, rate.angularVelocity};
}

}  // namespace

Eigen::Vector3d weightAndBuoyancy(const RigidBody& body, double fluidDensity, const Eigen::Vector3d& g)
{
  return (body.mass - fluidDensity * body.volume) * g;
}

Eigen::Quaterniond rotationQuaternion(const Eigen::Vector3d& phi)
{
  const double angle = phi.norm();
  // sin(angle/2)/angle, by its series where the quotient would lose digits.
  const double s = angle > 1e-4 ? std::sin(0.5 * angle) / angle : 0.5 - angle * angle / 48.0;
  const Eigen::Vector3d v = s * phi;
  return Eigen::Quaterniond(std::cos(0.5 * angle), v.x(), v.y(), v.z());
}

BodyAcceleration bodyAcceleration(const RigidBody& body, const RigidBodyState& state, const BodyLoads& loads, double t)
{
  switch (body.motion) {
  case BodyMotion::fixed: return {};
  case BodyMotion::prescribed: return prescribedAcceleration(body, t);
  case BodyMotion::free: break;
  }
  checkOrientation(body, state);
  const FreeBody f = freeBody(body);
  const Eigen::Matrix3d r = state.orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d w = r.transpose() * state.angularVelocity;
  return {inPlane(body.planeNormal, loads.force() / f.mass), r * angularRate(f, r, w, loads.moment(), body.planeNormal)};
}

BodyStage predictBody(const RigidBody& body, const BodyLoads& loads, double t, double dt)
{
  checkStep(body, t, dt);
  checkOrientation(body, body.state);
  if (body.motion == BodyMotion::fixed)
    return fixedStage(body);
  BodyStage s;
  s.state = normalised(body.state);  // x^n, q^n: the body stays put during the stages
  if (body.motion == BodyMotion::prescribed) {
    const PrescribedVelocity v = prescribedAt(body.prescribed, t + dt, body.name);
    s.state.velocity = v.velocity;
    s.state.angularVelocity = v.angularVelocity;
    s.acceleration = prescribedAcceleration(body, t + dt);
    return s;
  }
  const FreeBody f = freeBody(body);
  const Eigen::Matrix3d r = s.state.orientation.toRotationMatrix();
  const Eigen::Vector3d w = r.transpose() * body.state.angularVelocity;  // W^n
  const Eigen::Vector3d a = inPlane(body.planeNormal, loads.force() / f.mass);  // (34)
  const Eigen::Vector3d dw = angularRate(f, r, w, loads.moment(), body.planeNormal); // (35)
  s.state.velocity = body.state.velocity + dt * a;                         // (20)
  s.state.angularVelocity = r * (w + dt * dw);
  s.acceleration = {a, r * dw};
  return s;
}

BodyStage correctBody(const RigidBody& body, const BodyStage& predicted, const BodyLoads& loads, double t, double dt)
{
  checkStep(body, t, dt);
  checkOrientation(body, body.state);
  if (body.motion == BodyMotion::fixed)
    return fixedStage(body);
  const RigidBodyState& n = body.state;
  const Eigen::Quaterniond qn = n.orientation.normalized();
  BodyStage s;
  if (body.motion == BodyMotion::prescribed) {
    const PrescribedVelocity v = prescribedAt(body.prescribed, t + dt, body.name);
    const PrescribedVelocity integral = prescribedIntegral(body.prescribed, t, t + dt, body.name);
    s.state.position = n.position + integral.velocity;
    s.state.orientation = (rotationQuaternion(integral.angularVelocity) * qn).normalized();
    s.state.velocity = v.velocity;
    s.state.angularVelocity = v.angularVelocity;
    s.acceleration = prescribedAcceleration(body, t + dt);
    return s;
  }
  const FreeBody f = freeBody(body);
  const Eigen::Matrix3d r = qn.toRotationMatrix();
  const Eigen::Vector3d wn = r.transpose() * n.angularVelocity;                  // W^n
  const Eigen::Vector3d wStar = r.transpose() * predicted.state.angularVelocity;  // W*
  const Eigen::Vector3d a = inPlane(body.planeNormal, loads.force() / f.mass);    // F(f*), (34)
  const Eigen::Vector3d dw = angularRate(f, r, wStar, loads.moment(), body.planeNormal); // F(f*), (35)
  const Eigen::Vector3d v1 = 0.5 * (predicted.state.velocity + n.velocity + dt * a);  // (21)-(22)
  const Eigen::Vector3d w1 = 0.5 * (wStar + wn + dt * dw);
  s.state.position = n.position + 0.5 * dt * (n.velocity + v1);  // (23), trapezoid
  s.state.orientation = (qn * rotationQuaternion(0.5 * dt * (wn + w1))).normalized();
  const Eigen::Matrix3d r1 = s.state.orientation.toRotationMatrix();
  s.state.velocity = v1;
  s.state.angularVelocity = r1 * w1;
  s.acceleration = {a, r1 * dw};
  return s;
}

}  // namespace gcsph::solids
