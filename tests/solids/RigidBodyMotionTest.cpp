// RigidBodyMotion.hpp: (34)-(35) with (28) in the two-stage predictor-corrector.
// - torque-free rotation of an asymmetric body (I = diag(1, 2, 3), w off the principal
//   axes): kinetic energy and world angular momentum conserved over 10^4 steps, second-order
//   convergence of w and q as dt halves;
// - free fall in vacuum (rho_f = 0) and with buoyancy: the exact parabola to round-off;
// - a constant moment about a principal axis: the exact angle (theta = M t^2 / (2 I));
// - fixed bodies never move; prescribed bodies follow their table (position and angle are
//   the exact integrals); the quaternion stays unit;
// - the stage accelerations for (25), weight and buoyancy (28), and the errors;
// - planarMotion: in the plane and about its normal only, at the constraint's exact rates.
#include "solids/RigidBodyMotion.hpp"

#include "core/Error.hpp"
#include "solids/RigidBody.hpp"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>

using namespace gcsph::solids;
using Eigen::Vector3d;

namespace {

using LoadsAt = std::function<BodyLoads(const RigidBodyState&)>;

// One step as the solver runs it: loads of stage 1, predict, loads of stage 2, correct.
void step(RigidBody& body, const LoadsAt& loads, double t, double dt)
{
  const BodyStage predicted = predictBody(body, loads(body.state), t, dt);
  body.state = correctBody(body, predicted, loads(predicted.state), t, dt).state;
}

BodyLoads noLoads(const RigidBodyState&)
{
  return {};
}

RigidBody asymmetricBody()
{
  RigidBody b;
  b.name = "tumbler";
  b.motion = BodyMotion::free;
  b.density = 1.0;
  b.volume = 1.0;
  b.mass = 1.0;
  b.inertiaBody = Eigen::Vector3d(1, 2, 3).asDiagonal();
  b.state.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vector3d(1, 1, 0).normalized()));
  // w off the principal axes (body frame (1, 0.2, 0.6)), given in the world frame.
  b.state.angularVelocity = b.state.orientation * Vector3d(1.0, 0.2, 0.6);
  return b;
}

double kineticEnergy(const RigidBody& b)
{
  const Eigen::Matrix3d r = b.state.orientation.toRotationMatrix();
  const Vector3d w = r.transpose() * b.state.angularVelocity;
  return 0.5 * w.dot(b.inertiaBody * w);
}

Vector3d angularMomentum(const RigidBody& b)
{
  const Eigen::Matrix3d r = b.state.orientation.toRotationMatrix();
  return r * b.inertiaBody * r.transpose() * b.state.angularVelocity;
}

RigidBody runTorqueFree(double dt, int steps)
{
  RigidBody b = asymmetricBody();
  for (int k = 0; k < steps; ++k)
    step(b, noLoads, k * dt, dt);
  return b;
}

// The difference of two end states: world angular velocity and rotation matrix.
double stateDifference(const RigidBody& a, const RigidBody& b)
{
  const double dw = (a.state.angularVelocity - b.state.angularVelocity).norm();
  const double dr = (a.state.orientation.toRotationMatrix() - b.state.orientation.toRotationMatrix()).norm();
  return std::max(dw, dr);
}

}  // namespace

TEST(RigidBodyMotion, TorqueFreeRotationConservesEnergyAndAngularMomentum)
{
  RigidBody b = asymmetricBody();
  const double e0 = kineticEnergy(b);
  const Vector3d l0 = angularMomentum(b);
  double worstE = 0, worstL = 0, worstUnit = 0;
  const double dt = 1e-3;
  for (int k = 0; k < 10000; ++k) {
    step(b, noLoads, k * dt, dt);
    worstE = std::max(worstE, std::abs(kineticEnergy(b) - e0) / e0);
    worstL = std::max(worstL, (angularMomentum(b) - l0).norm() / l0.norm());
    worstUnit = std::max(worstUnit, std::abs(b.state.orientation.norm() - 1.0));
  }
  // Second order: the drift over t = 10 (about 3 tumbling periods) is O(dt^2).
  EXPECT_LT(worstE, 1e-8) << "relative kinetic-energy drift";
  EXPECT_LT(worstL, 1e-6) << "relative angular-momentum drift";
  EXPECT_LT(worstUnit, 4e-16) << "the quaternion left the unit sphere";
  // The body did tumble: w moved well away from its start.
  EXPECT_GT((b.state.angularVelocity - asymmetricBody().state.angularVelocity).norm(), 0.1);
  std::printf("torque-free, dt = 1e-3, 10^4 steps: |dE|/E = %.3g, |dL|/|L| = %.3g, ||q| - 1| = %.3g\n", worstE, worstL,
              worstUnit);
}

TEST(RigidBodyMotion, TorqueFreeRotationConvergesAtSecondOrder)
{
  // Successive differences at dt, dt/2, dt/4 over t = 2: ratio 4 for a second-order scheme.
  const double t = 2.0;
  const RigidBody a = runTorqueFree(t / 50, 50);
  const RigidBody b = runTorqueFree(t / 100, 100);
  const RigidBody c = runTorqueFree(t / 200, 200);
  const RigidBody d = runTorqueFree(t / 400, 400);
  const double r1 = stateDifference(a, b) / stateDifference(b, c);
  const double r2 = stateDifference(b, c) / stateDifference(c, d);
  std::printf("torque-free convergence ratios as dt halves: %.3f, %.3f (4 = second order)\n", r1, r2);
  EXPECT_NEAR(r1, 4.0, 0.4);
  EXPECT_NEAR(r2, 4.0, 0.2);
}

TEST(RigidBodyMotion, FreeFallInVacuumFollowsTheParabolaExactly)
{
  RigidBody b;
  b.name = "ball";
  b.density = 2500;
  b.volume = 1e-3;
  b.mass = 2.5;
  b.inertiaBody = Eigen::Matrix3d::Identity() * 1e-3;
  const Vector3d x0(0.1, 2.0, -0.3), v0(1.5, 3.0, 0.25), g(0, -9.81, 0);
  b.state.position = x0;
  b.state.velocity = v0;
  const LoadsAt weight = [&](const RigidBodyState&) {
    BodyLoads l;
    l.gravityForce = weightAndBuoyancy(b, 0.0, g);  // rho_f = 0: m g
    return l;
  };
  const double dt = 1e-3;
  double worstX = 0, worstV = 0;
  for (int k = 0; k < 1000; ++k) {
    step(b, weight, k * dt, dt);
    const double t = (k + 1) * dt;
    worstX = std::max(worstX, (b.state.position - (x0 + v0 * t + 0.5 * g * t * t)).norm());
    worstV = std::max(worstV, (b.state.velocity - (v0 + g * t)).norm());
  }
  EXPECT_LT(worstX, 1e-13) << "position off the parabola";
  EXPECT_LT(worstV, 1e-13) << "velocity off v0 + g t";
  EXPECT_EQ(b.state.angularVelocity, Vector3d::Zero());
  EXPECT_EQ(b.state.orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

TEST(RigidBodyMotion, BuoyancyScalesTheFall)
{
  // Density 1000 in a fluid of 500: (28) gives half the weight, a = g/2.
  RigidBody b;
  b.name = "cork";
  b.density = 1000;
  b.volume = 2e-3;
  b.mass = 2.0;
  b.inertiaBody = Eigen::Matrix3d::Identity();
  const Vector3d g(0, 0, -9.81);
  EXPECT_TRUE(weightAndBuoyancy(b, 500.0, g).isApprox(Vector3d(0, 0, -9.81)));
  const LoadsAt w = [&](const RigidBodyState&) {
    BodyLoads l;
    l.gravityForce = weightAndBuoyancy(b, 500.0, g);
    return l;
  };
  const double dt = 0.01;
  for (int k = 0; k < 100; ++k)
    step(b, w, k * dt, dt);
  EXPECT_NEAR(b.state.position.z(), 0.25 * g.z(), 1e-13);  // (g/2) t^2 / 2 at t = 1
  EXPECT_NEAR(b.state.velocity.z(), 0.5 * g.z(), 1e-13);
  // Lighter than the fluid: buoyancy wins.
  EXPECT_GT(weightAndBuoyancy(b, 2000.0, g).z(), 0.0);
}

TEST(RigidBodyMotion, ConstantMomentAboutAPrincipalAxisGivesTheExactAngle)
{
  RigidBody b = asymmetricBody();
  b.name = "spinner";
  // Body axis y (I = 2) turned onto the world z axis; start at rest.
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.5 * M_PI, Vector3d::UnitX()));
  ASSERT_TRUE((q0 * Vector3d::UnitY()).isApprox(Vector3d::UnitZ()));
  b.state.orientation = q0;
  b.state.angularVelocity.setZero();
  const double moment = 0.7;
  const LoadsAt torque = [&](const RigidBodyState&) {
    BodyLoads l;
    l.pressureMoment = Vector3d(0, 0, moment);
    return l;
  };
  const double dt = 1e-2;
  double worst = 0;
  for (int k = 0; k < 500; ++k) {
    step(b, torque, k * dt, dt);
    const double t = (k + 1) * dt;
    const double theta = 0.5 * (moment / 2.0) * t * t;
    const Eigen::Quaterniond exact = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Vector3d::UnitZ())) * q0;
    worst = std::max(worst, exact.angularDistance(b.state.orientation));
    EXPECT_NEAR(b.state.angularVelocity.z(), moment / 2.0 * t, 1e-12);  // round-off of 500 frame changes
    EXPECT_NEAR(b.state.angularVelocity.head<2>().norm(), 0.0, 1e-12);
  }
  EXPECT_LT(worst, 1e-11) << "angle off M t^2 / (2 I) (theta reaches 21.9 rad)";
  std::printf("constant moment, 500 steps: worst angle error %.3g rad\n", worst);
}

TEST(RigidBodyMotion, FixedBodiesNeverMove)
{
  RigidBody b = asymmetricBody();
  b.motion = BodyMotion::fixed;
  b.state.position = Vector3d(1, 2, 3);
  b.state.velocity = Vector3d(5, 0, 0);  // ignored: a fixed body has no velocity
  const RigidBodyState start = b.state;
  const LoadsAt pushed = [](const RigidBodyState&) {
    BodyLoads l;
    l.pressureForce = Vector3d(10, 20, 30);
    l.viscousMoment = Vector3d(1, 1, 1);
    return l;
  };
  for (int k = 0; k < 100; ++k) {
    const BodyStage p = predictBody(b, pushed(b.state), k * 0.01, 0.01);
    const BodyStage e = correctBody(b, p, pushed(p.state), k * 0.01, 0.01);
    for (const BodyStage* s : {&p, &e}) {
      EXPECT_EQ(s->state.position, start.position);
      EXPECT_EQ(s->state.orientation.coeffs(), start.orientation.normalized().coeffs());
      EXPECT_EQ(s->state.velocity, Vector3d::Zero());
      EXPECT_EQ(s->state.angularVelocity, Vector3d::Zero());
      EXPECT_EQ(s->acceleration.linear, Vector3d::Zero());
      EXPECT_EQ(s->acceleration.angular, Vector3d::Zero());
    }
    b.state = e.state;
  }
  EXPECT_EQ(bodyAcceleration(b, b.state, pushed(b.state), 0.0).linear, Vector3d::Zero());
}

TEST(RigidBodyMotion, PrescribedBodiesFollowTheirTable)
{
  RigidBody b;
  b.name = "stirrer";
  b.motion = BodyMotion::prescribed;
  b.prescribed.times = {0.0, 1.0, 2.0};
  b.prescribed.velocity = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(1, 2, 0)};
  b.prescribed.angularVelocity = {Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(0, 0, 3)};
  b.state.position = Vector3d(0.5, 0, 0);
  // Exact integrals of the table: x(t) and the angle about z.
  const auto xExact = [](double t) {
    if (t <= 1)
      return Vector3d(0.5 + 0.5 * t * t, 0, 0);
    const double s = std::min(t, 2.0) - 1;
    Vector3d x(1.0 + s, s * s, 0);
    if (t > 2)
      x += (t - 2) * Vector3d(1, 2, 0);
    return x;
  };
  const auto angleExact = [](double t) {
    if (t <= 1)
      return 0.5 * t * t;
    const double s = std::min(t, 2.0) - 1;
    return 0.5 + s + s * s + 3 * std::max(t - 2, 0.0);
  };
  for (const double dt : {0.01, 0.3}) {  // 0.3: steps with a row inside
    SCOPED_TRACE(dt);
    RigidBody body = b;
    for (int k = 0; k < 10; ++k) {
      const double t = k * dt;
      const BodyStage p = predictBody(body, {}, t, dt);
      EXPECT_EQ(p.state.position, body.state.position) << "the body stays put during the stages";
      EXPECT_EQ(p.state.velocity, prescribedAt(b.prescribed, t + dt, b.name).velocity) << "f* estimates t + dt";
      const BodyStage e = correctBody(body, p, {}, t, dt);
      body.state = e.state;
      EXPECT_LT((body.state.position - xExact(t + dt)).norm(), 1e-13);
      const Eigen::Quaterniond exact(Eigen::AngleAxisd(angleExact(t + dt), Vector3d::UnitZ()));
      EXPECT_LT(exact.angularDistance(body.state.orientation), 1e-13);
      EXPECT_EQ(body.state.velocity, prescribedAt(b.prescribed, t + dt, b.name).velocity);
      EXPECT_EQ(body.state.angularVelocity, prescribedAt(b.prescribed, t + dt, b.name).angularVelocity);
      EXPECT_NEAR(body.state.orientation.norm(), 1.0, 1e-15);
    }
  }
  // The surface acceleration of (25): the slope of the table at the stage's time.
  const BodyStage p = predictBody(b, {}, 1.2, 0.1);
  EXPECT_TRUE(p.acceleration.linear.isApprox(Vector3d(0, 2, 0)));
  EXPECT_TRUE(p.acceleration.angular.isApprox(Vector3d(0, 0, 2)));
  EXPECT_TRUE(bodyAcceleration(b, b.state, {}, 0.5).linear.isApprox(Vector3d(1, 0, 0)));
}

TEST(RigidBodyMotion, StageAccelerationsAreTheRatesOf34And35)
{
  RigidBody b = asymmetricBody();
  b.mass = 2.0;
  BodyLoads l;
  l.pressureForce = Vector3d(1, 2, 3);
  l.gravityForce = Vector3d(0, -4, 0);
  l.contactMoment = Vector3d(0.5, -0.25, 1.0);
  const BodyAcceleration a = bodyAcceleration(b, b.state, l, 0.0);
  EXPECT_TRUE(a.linear.isApprox(Vector3d(0.5, -1, 1.5)));
  // (35) in the body frame, by hand: I dW/dt = R^T M - W x (I W).
  const Eigen::Matrix3d r = b.state.orientation.toRotationMatrix();
  const Vector3d w = r.transpose() * b.state.angularVelocity;
  const Vector3d dw = b.inertiaBody.inverse() * (r.transpose() * l.moment() - w.cross(b.inertiaBody * w));
  EXPECT_TRUE(a.angular.isApprox(r * dw, 1e-14));
  const BodyStage p = predictBody(b, l, 0.0, 1e-3);
  EXPECT_TRUE(p.acceleration.linear.isApprox(a.linear));
  EXPECT_TRUE(p.acceleration.angular.isApprox(a.angular));
  EXPECT_TRUE(p.state.velocity.isApprox(1e-3 * a.linear));
  EXPECT_EQ(p.state.position, b.state.position);
  // The corrector's acceleration is the rate at the stage state (for the next step's (25)).
  const BodyStage e = correctBody(b, p, l, 0.0, 1e-3);
  const BodyAcceleration aStar = bodyAcceleration(b, p.state, l, 0.0);
  EXPECT_TRUE(e.acceleration.linear.isApprox(aStar.linear));
  const Eigen::Matrix3d r1 = e.state.orientation.toRotationMatrix();
  EXPECT_TRUE(e.acceleration.angular.isApprox(r1 * r.transpose() * aStar.angular, 1e-14));
}

TEST(RigidBodyMotion, RotationQuaternionIsTheExponentialMap)
{
  for (const Vector3d& phi : {Vector3d(0, 0, 0), Vector3d(1e-9, 0, 0), Vector3d(3e-5, -2e-5, 1e-5),
                             Vector3d(0.3, -0.2, 0.1), Vector3d(0, 3.0, 0), Vector3d(4, 5, -6)}) {
    const Eigen::Quaterniond q = rotationQuaternion(phi);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    const double angle = phi.norm();
    const Eigen::Quaterniond ref = angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle))
                                             : Eigen::Quaterniond::Identity();
    EXPECT_LT(q.angularDistance(ref), 1e-15) << phi.transpose();
    EXPECT_LT((q.coeffs() - ref.coeffs()).norm(), 1e-15) << phi.transpose();
  }
}

TEST(RigidBodyMotion, RejectsBadBodiesAndStepsNamingTheBody)
{
  const auto expectError = [](const RigidBody& b, double dt, const char* what) {
    try {
      predictBody(b, {}, 0.0, dt);
      ADD_FAILURE() << "accepted " << what;
    } catch (const gcsph::core::Error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + b.name + "'"), std::string::npos) << e.what();
    }
  };
  RigidBody b = asymmetricBody();
  expectError(b, 0.0, "dt = 0");
  expectError(b, -1e-3, "a negative dt");
  expectError(b, NAN, "dt = NaN");
  RigidBody massless = b;
  massless.mass = 0;
  expectError(massless, 1e-3, "zero mass");
  RigidBody flat = b;
  flat.inertiaBody(2, 2) = 0;
  expectError(flat, 1e-3, "a singular inertia");
  RigidBody skew = b;
  skew.inertiaBody(0, 1) = 0.5;
  expectError(skew, 1e-3, "an unsymmetric inertia");
  RigidBody unnormed = b;
  unnormed.state.orientation.coeffs() *= 1.1;
  expectError(unnormed, 1e-3, "a non-unit quaternion");
  RigidBody table = b;
  table.motion = BodyMotion::prescribed;  // with an empty table
  expectError(table, 1e-3, "an empty prescribed table");
  EXPECT_THROW(bodyAcceleration(massless, massless.state, {}, 0.0), gcsph::core::Error);
}

// planarMotion (PlanarConstraint.hpp): under a constant force and moment with components
// out of the plane z = const, a body whose inertia is not diagonal in the world frame (turned
// 30 deg about z, off-diagonal body terms) moves in the plane and turns about z only, at the
// exact rates of the constraint: a = (F_x, F_y, 0) / m, d w_z / dt = M_z / (n . I_w n).
// Unconstrained, the same loads tilt it (checked, so that the test can fail).
TEST(RigidBodyMotion, PlanarMotionKeepsTheBodyInItsPlane)
{
  const auto body = [](bool planar) {
    RigidBody b = asymmetricBody(); // mass 1, at rest below
    b.name = "prism";
    b.state.angularVelocity.setZero();
    Eigen::Matrix3d i;
    i << 1.0, 0.1, 0.2, 0.1, 2.0, 0.3, 0.2, 0.3, 3.0;
    b.inertiaBody = i;
    b.state.position = Vector3d(0.1, 0.2, 0.5);
    b.state.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5236, Vector3d::UnitZ()));
    if (planar) b.planeNormal = Vector3d::UnitZ();
    return b;
  };
  BodyLoads loads;
  loads.pressureForce = Vector3d(1.0, -2.0, 3.0);
  loads.pressureMoment = Vector3d(0.4, -0.5, 0.6);
  const LoadsAt constant = [&](const RigidBodyState&) { return loads; };
  RigidBody planar = body(true), free = body(false);
  const double dt = 1e-3;
  const int n = 200;
  const Eigen::Matrix3d r0 = planar.state.orientation.toRotationMatrix();
  const double izz = Vector3d::UnitZ().dot(r0 * planar.inertiaBody * r0.transpose() * Vector3d::UnitZ());
  for (int k = 0; k < n; ++k) {
    step(planar, constant, k * dt, dt);
    step(free, constant, k * dt, dt);
  }
  const double t = n * dt;
  EXPECT_EQ(planar.state.position.z(), 0.5);
  EXPECT_EQ(planar.state.velocity.z(), 0.0);
  EXPECT_NEAR(planar.state.velocity.x(), 1.0 * t, 1e-12);
  EXPECT_NEAR(planar.state.velocity.y(), -2.0 * t, 1e-12);
  EXPECT_NEAR(planar.state.position.x(), 0.1 + 0.5 * t * t, 1e-12);
  EXPECT_LT(planar.state.angularVelocity.head<2>().norm(), 1e-14);
  EXPECT_NEAR(planar.state.angularVelocity.z(), 0.6 / izz * t, 1e-12);
  // Turned about z only: the quaternion's x and y parts stay zero, its angle grows as M t^2 / (2 I).
  EXPECT_LT(std::hypot(planar.state.orientation.x(), planar.state.orientation.y()), 1e-14);
  const double angle = 2.0 * std::atan2(planar.state.orientation.z(), planar.state.orientation.w());
  EXPECT_NEAR(angle - 0.5236, 0.6 / izz * t * t / 2, 1e-10);
  // The stage acceleration (25) uses is the constrained one.
  const BodyAcceleration a = bodyAcceleration(planar, planar.state, loads, t);
  EXPECT_EQ(a.linear.z(), 0.0);
  EXPECT_LT(a.angular.head<2>().norm(), 1e-14);
  // Without the constraint the same loads move it along z and tilt it.
  EXPECT_GT(std::abs(free.state.velocity.z()), 0.1 * t);
  EXPECT_GT(free.state.angularVelocity.head<2>().norm(), 0.01 * t);
}
