// Coulomb friction in pure DEM (libraries/solids ContactLaw.hpp, DemStepper.hpp), on an
// inclined floor made by tilting gravity: g = g (sin a, -cos a, 0) over the floor y = 0.
//  - a cube above the friction angle (a = 30 degrees, mu = 0.3) slides with the
//    acceleration g (sin a - mu cos a), within 1 %;
//  - below it (a = 10 degrees) the cube sticks: after its first bounces it creeps no
//    further (the tangential spring holds m g sin a) and comes to rest;
//  - a sphere at a = 10 degrees rolls without slipping (tan a < 7 mu / 2): acceleration
//    (5/7) g sin a, within 1 %;
//  - a floor that slides (a movingWall) drags a cube at mu g until it rides along;
//  - rolling friction (ContactLaw.hpp, Rolling): a sphere rolling on a level floor slows at
//    (5/7) mu_r g within 1 %, stops and stays put; without it, it rolls on;
//  - planarMotion in the sub-steps: on a slope along its normal a planar cube stays put.
#include "DemSceneSupport.hpp"
#include "geometry/PolyhedronBuilders.hpp"
#include "geometry/Sphere.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>

namespace gcsph::solids {
namespace {

using Eigen::Vector3d;

constexpr double g = 9.81, mu = 0.3, e = 0.5, tc = 1e-3;

DemStepper incline(double degrees, const DemBody& body)
{
  const ContactParameters p{e, tc, mu}; // e, t_c, mu
  DemScene scene;
  scene.contact = ContactSettings::uniform(p);
  const double a = degrees * std::numbers::pi / 180.0;
  scene.gravity = g * Vector3d(std::sin(a), -std::cos(a), 0);
  scene.walls = contactWalls(test::boxWithWalls({-1, 0, -1}, {1, 1, 1}, {2}));
  scene.bodies = {body};
  return DemStepper(scene);
}

// The mean acceleration along x between t1 and t2, the body starting at rest on the floor.
double accelerationAlongSlope(DemStepper& dem, const RigidBodyState& start, double t1, double t2)
{
  DemState s = dem.start({start});
  dem.advance(s, t1);
  const double v1 = s.bodies[0].velocity.x();
  dem.advance(s, t2 - t1);
  return (s.bodies[0].velocity.x() - v1) / (t2 - t1);
}

TEST(DemFriction, CubeSlidesAboveTheFrictionAngle)
{
  const double side = 1e-2, degrees = 30.0, a = degrees * std::numbers::pi / 180.0;
  DemStepper dem = incline(degrees, test::demBody("cube", geometry::cuboid(Vector3d::Constant(side)), 2500));
  const double measured = accelerationAlongSlope(dem, test::at({0, 0.5 * side, 0}), 0.05, 0.25);
  const double expected = g * (std::sin(a) - mu * std::cos(a));
  std::printf("cube at 30 degrees: acceleration %.6g m/s^2, g (sin a - mu cos a) = %.6g (%.3g %%)\n", measured,
              expected, 100 * (measured / expected - 1));
  EXPECT_NEAR(measured / expected, 1.0, 0.01);
}

TEST(DemFriction, CubeSticksBelowTheFrictionAngle)
{
  const double side = 1e-2, degrees = 10.0, a = degrees * std::numbers::pi / 180.0;
  ASSERT_LT(std::tan(a), mu);
  DemStepper dem = incline(degrees, test::demBody("cube", geometry::cuboid(Vector3d::Constant(side)), 2500));
  DemState s = dem.start({test::at({0, 0.5 * side, 0})});
  // The spring's stretch that holds m g sin a: k_t = (2/7) k, k = m (pi^2 + ln^2 e) / t_c^2.
  const double lnE = std::log(e);
  const double stretch = g * std::sin(a) * tc * tc / ((2.0 / 7.0) * (std::numbers::pi * std::numbers::pi + lnE * lnE));
  dem.advance(s, 0.05);
  const double x1 = s.bodies[0].position.x();
  dem.advance(s, 0.2);
  const double creep = s.bodies[0].position.x();
  std::printf("cube at 10 degrees: moved %.3g m by 0.05 s, %.3g m by 0.25 s; spring stretch %.3g m; speed %.3g m/s\n",
              x1, creep, stretch, s.bodies[0].velocity.norm());
  // Set down touching the floor with no normal force yet, the cube slips a little during
  // its first bounces (a few stretches), then holds: no creep at all after them.
  EXPECT_LT(std::abs(creep), 5.0 * stretch);
  EXPECT_LT(std::abs(creep - x1), 1e-3 * stretch);
  EXPECT_LT(s.bodies[0].velocity.norm(), 1e-9);
}

TEST(DemFriction, SphereRollsWithoutSlipping)
{
  const double r = 5e-3, degrees = 10.0, a = degrees * std::numbers::pi / 180.0;
  ASSERT_LT(std::tan(a), 3.5 * mu);
  DemStepper dem = incline(degrees, test::demBody("ball", geometry::Sphere({0, 0, 0}, r), 2500));
  const double measured = accelerationAlongSlope(dem, test::at({0, r, 0}), 0.05, 0.25);
  const double expected = 5.0 / 7.0 * g * std::sin(a);
  std::printf("sphere at 10 degrees: acceleration %.6g m/s^2, (5/7) g sin a = %.6g (%.3g %%)\n", measured, expected,
              100 * (measured / expected - 1));
  EXPECT_NEAR(measured / expected, 1.0, 0.01);
}

// A moving wall rubs through friction: a cube set on a floor sliding at U along x is
// dragged at mu g until it moves with the floor, then rides along. Also the walls of a
// domain: noSlip and movingWall faces are walls, symmetry faces are not.
TEST(DemFriction, MovingFloorDragsTheCubeAlong)
{
  const double side = 1e-2, U = 0.2;
  geometry::BoxDomain domain = test::boxWithWalls({-1, 0, -1}, {1, 1, 1}, {2, 3});
  domain.faces[2].type = geometry::FaceCondition::movingWall;
  domain.faces[2].wallVelocity = Vec3d{U, 0, 0.5}; // the normal part is dropped: a wall slides in its plane
  const std::vector<ContactWall> walls = contactWalls(domain);
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[0].name, "yMin");
  EXPECT_EQ(walls[1].name, "yMax");
  EXPECT_EQ(walls[1].plane.normal, Vector3d(0, -1, 0));
  EXPECT_EQ(walls[1].plane.offset, -1.0);
  domain.faces[2].wallVelocity = Vec3d{U, 0, 0};
  const ContactParameters p{e, tc, mu}; // e, t_c, mu
  DemScene scene;
  scene.contact = ContactSettings::uniform(p);
  scene.gravity = Vector3d(0, -g, 0);
  scene.walls = contactWalls(domain);
  scene.bodies = {test::demBody("cube", geometry::cuboid(Vector3d::Constant(side)), 2500)};
  DemStepper dem(scene);
  DemState s = dem.start({test::at({0, 0.5 * side, 0})});
  dem.advance(s, 0.01);
  const double v1 = s.bodies[0].velocity.x();
  dem.advance(s, 0.02);
  const double measured = (s.bodies[0].velocity.x() - v1) / 0.02;
  std::printf("cube on a floor moving at %.3g m/s: dragged at %.6g m/s^2, mu g = %.6g\n", U, measured, mu * g);
  EXPECT_NEAR(measured / (mu * g), 1.0, 0.01);
  dem.advance(s, 0.2); // U / (mu g) = 0.068 s to catch up
  EXPECT_NEAR(s.bodies[0].velocity.x(), U, 1e-6);
  EXPECT_NEAR(s.bodies[0].velocity.z(), 0.0, 1e-12);
}

// A sphere rolling at v0 on a level floor with rolling friction mu_r: M_r = mu_r R m g
// against the roll, friction keeping it from slipping, so m a = F_t, I alpha = R F_t + M_r,
// a = -R alpha: a = -mu_r g / (1 + I / (m R^2)) = -(5/7) mu_r g.
struct Rolling {
  double acceleration = 0.0; // mean dv/dt over [0.02, 0.1] s
  double vStop = 0.0;        // |v| at 0.3 s
  double creep = 0.0;        // |x(0.5) - x(0.3)|
};

Rolling rollOnFloor(double rollingFriction)
{
  const double r = 5e-3, v0 = 0.05;
  ContactParameters p{e, tc, mu};
  p.rollingFriction = rollingFriction;
  DemScene scene;
  scene.contact = ContactSettings::uniform(p);
  scene.gravity = Vector3d(0, -g, 0);
  scene.walls = contactWalls(test::boxWithWalls({-1, 0, -1}, {1, 1, 1}, {2}));
  scene.bodies = {test::demBody("ball", geometry::Sphere({0, 0, 0}, r), 2500)};
  DemStepper dem(scene);
  RigidBodyState start = test::at({0, r, 0}, Eigen::Quaterniond::Identity(), {v0, 0, 0});
  start.angularVelocity = Vector3d(0, 0, -v0 / r); // rolling, not slipping
  DemState s = dem.start({start});
  Rolling out;
  dem.advance(s, 0.02);
  const double v1 = s.bodies[0].velocity.x();
  dem.advance(s, 0.08);
  out.acceleration = (s.bodies[0].velocity.x() - v1) / 0.08;
  dem.advance(s, 0.2);
  out.vStop = s.bodies[0].velocity.norm();
  const double x = s.bodies[0].position.x();
  dem.advance(s, 0.2);
  out.creep = std::abs(s.bodies[0].position.x() - x);
  return out;
}

TEST(DemFriction, RollingFrictionStopsARollingSphere)
{
  const double rollingFriction = 0.05, expected = -5.0 / 7.0 * rollingFriction * g; // stops after 0.14 s
  const Rolling with = rollOnFloor(rollingFriction);
  std::printf("sphere rolling with mu_r = %.3g: acceleration %.6g m/s^2, -(5/7) mu_r g = %.6g (%.3g %%); |v| %.3g m/s "
              "at 0.3 s, creep %.3g m over the next 0.2 s\n",
              rollingFriction, with.acceleration, expected, 100 * (with.acceleration / expected - 1), with.vStop,
              with.creep);
  EXPECT_NEAR(with.acceleration / expected, 1.0, 0.01);
  EXPECT_LT(with.vStop, 1e-5);
  EXPECT_LT(with.creep, 1e-7);
  const Rolling without = rollOnFloor(0.0);
  std::printf("sphere rolling without rolling friction: acceleration %.3g m/s^2, |v| %.6g m/s at 0.3 s\n",
              without.acceleration, without.vStop);
  EXPECT_LT(std::abs(without.acceleration), 1e-3 * std::abs(expected));
  EXPECT_NEAR(without.vStop, 0.05, 1e-4);
}

// planarMotion in the DEM sub-steps (DemStepper, PlanarConstraint.hpp): on the 30 degree
// incline, its slope turned to run along z (g = g (0, -cos a, -sin a)), a planar cube (n = z)
// cannot slide down it or tip over: it settles on the floor at rest, at its z, untilted;
// the same cube unconstrained slides down the slope at g (sin a - mu cos a).
TEST(DemFriction, PlanarMotionHoldsTheCubeOffTheSlopeAlongItsNormal)
{
  const double side = 1e-2, a = 30.0 * std::numbers::pi / 180.0;
  const auto run = [&](bool planar) {
    DemBody cube = test::demBody("cube", geometry::cuboid(Vector3d::Constant(side)), 2500);
    if (planar) cube.planeNormal = Vector3d::UnitZ();
    DemScene scene;
    scene.contact = ContactSettings::uniform(ContactParameters{e, tc, mu});
    scene.gravity = g * Vector3d(0, -std::cos(a), -std::sin(a));
    scene.walls = contactWalls(test::boxWithWalls({-1, 0, -1}, {1, 1, 1}, {2}));
    scene.bodies = {cube};
    DemStepper dem(scene);
    DemState s = dem.start({test::at({0, 0.5 * side, 0})});
    dem.advance(s, 0.2);
    return s.bodies[0];
  };
  const RigidBodyState planar = run(true), free = run(false);
  EXPECT_EQ(planar.position.z(), 0.0);
  EXPECT_EQ(planar.velocity.z(), 0.0);
  EXPECT_LT(planar.angularVelocity.head<2>().norm(), 1e-12);
  EXPECT_LT(std::hypot(planar.orientation.x(), planar.orientation.y()), 1e-12);
  EXPECT_LT(planar.velocity.norm(), 1e-6);
  EXPECT_NEAR(planar.position.y(), 0.5 * side, 1e-3 * side); // resting on the spring (8e-7 m)
  EXPECT_LT(free.velocity.z(), -0.5 * g * (std::sin(a) - mu * std::cos(a)) * 0.2);
}

} // namespace
} // namespace gcsph::solids
