// Contact inside the coupled step (solids::CoupledSolver with a DemScene, issue 6) on the
// sphere in a closed box of CoupledCaseSupport.hpp (delta0 = 1 mm, r = 3 mm):
// - a heavy sphere (rho_s = 2 rho0, gravity on the solid only) released at rest touching the
//   floor comes to rest on it: the floor's contact force holds (28) against the fluid's
//   loads (the net force below 3 % of the weight less buoyancy), it sinks into the floor
//   by about the static overlap of the spring, never by more than twice that, and the
//   state's one contact is with the wall yMin;
// - a sphere that touches nothing runs bit for bit as without the contact block;
// - a scene that does not describe the bodies is an error naming the body.
#include "solids/CoupledSolver.hpp"

#include "CoupledCaseSupport.hpp"
#include "core/Error.hpp"
#include "solids/ContactLaw.hpp"
#include "solids/ContactLogRows.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>
#include <memory>

using namespace gcsph;
using Eigen::Vector3d;

namespace {

using Solver = solids::CoupledSolver<double>;

// The DEM scene of the case's one sphere: the walls of the closed box, the law `p`.
solids::DemScene sphereScene(const test::SphereInBox& o, const test::CoupledCase& c,
                             const solids::ContactParameters& p)
{
  solids::DemScene scene;
  scene.contact = solids::ContactSettings::uniform(p);
  scene.walls = solids::contactWalls(test::closedBox(o.cells * o.delta0));
  solids::DemBody b;
  b.name = c.bodies[0].body.name;
  b.motion = c.bodies[0].body.motion;
  b.mass = c.bodies[0].body.mass;
  b.inertiaBody = c.bodies[0].body.inertiaBody;
  b.shape = std::make_shared<const solids::ContactShape>(solids::ContactShape::sphere(o.radius));
  b.material = scene.contact.material(solids::defaultBodyMaterial);
  scene.bodies.push_back(b);
  scene.gravity = o.gravity; // the solver sets it to zero: (28) comes with its loads
  return scene;
}

template <class T> bool sameBytes(const parallel::DeviceArray<T>& a, const parallel::DeviceArray<T>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.bytes()) == 0;
}

} // namespace

TEST(CoupledContact, AHeavySphereComesToRestOnTheFloor)
{
  test::SphereInBox o;
  o.density = 2 * o.rho0;
  o.centre = Vector3d(5e-3, o.radius, 5e-3); // touching the floor y = 0, at rest
  const test::CoupledCase c = test::buildSphereInBox(o);
  const double dt = c.settings.dt;
  const solids::ContactParameters law{0.3, 10 * dt, 0.3}; // e, t_c, mu
  Solver solver(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0, sphereScene(o, c, law));
  ASSERT_TRUE(solver.hasContact());
  EXPECT_EQ(solver.contactStepper().scene().gravity, Vector3d::Zero());
  EXPECT_EQ(solver.contactStepper().substep(), law.contactTime / 20);

  const solids::RigidBody& body = solver.bodies()[0];
  const Vector3d weight = solver.loads()[0].gravityForce; // (m - rho0 V) g
  ASSERT_LT(weight.y(), 0.0);
  // The floor's static overlap under the weight less buoyancy: |F_s| / k.
  const solids::NormalLaw spring = solids::linearSpringDashpot(law.restitution, law.contactTime, body.mass);
  const double staticOverlap = weight.norm() / spring.stiffness;
  const int steps = 80; // 8 contact times
  double deepest = 0;
  for (int k = 0; k < steps; ++k) {
    solver.step(k * dt);
    ASSERT_FALSE(solver.checkStability().has_value()) << "step " << k + 1;
    deepest = std::max(deepest, o.radius - solver.bodies()[0].state.position.y());
  }
  const solids::BodyLoads& l = solver.loads()[0];
  const Vector3d net = l.force();
  const solids::RigidBodyState& s = solver.bodies()[0].state;
  std::printf("sphere on the floor after %d steps: contact force %.4g N (weight less buoyancy %.4g N, fluid %.3g N), "
              "|net| / |F_s| = %.3g, overlap %.3g (static %.3g, deepest %.3g) delta0, |v| = %.3g m/s\n",
              steps, l.contactForce.y(), -weight.y(), (l.pressureForce + l.viscousForce).y(),
              net.norm() / weight.norm(), (o.radius - s.position.y()) / o.delta0, staticOverlap / o.delta0,
              deepest / o.delta0, s.velocity.norm());
  EXPECT_GT(l.contactForce.y(), 0.0) << "the floor pushes up";
  EXPECT_LT(net.norm(), 0.03 * weight.norm()) << "at rest: the contact holds (28) against the fluid's loads";
  EXPECT_LT(deepest, 2 * staticOverlap) << "it never sinks into the floor by more than twice the static overlap";
  EXPECT_GT(o.radius - s.position.y(), 0.5 * staticOverlap);
  EXPECT_LT(s.velocity.norm(), 1e-3 * std::sqrt(weight.norm() / body.mass * o.radius));
  const solids::DemState& state = solver.contactState();
  EXPECT_DOUBLE_EQ(state.time, steps * dt);
  const auto rows = solids::contactLogRows(solver.contactStepper().scene(), state, state.time);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].first, "wall:yMin");
  EXPECT_EQ(rows[0].second, "ball");
  EXPECT_NEAR(rows[0].normalForce, l.contactForce.y(), 0.05 * weight.norm());
  EXPECT_EQ(state.bodies[0].position, s.position) << "the DEM state follows the bodies";
}

TEST(CoupledContact, ASphereThatTouchesNothingRunsAsWithoutContact)
{
  test::SphereInBox o;
  o.density = 2 * o.rho0;
  const test::CoupledCase c = test::buildSphereInBox(o);
  const double dt = c.settings.dt;
  Solver plain(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0);
  Solver touching(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0,
                  sphereScene(o, c, solids::ContactParameters{0.5, 10 * dt, 0.3}));
  for (int k = 0; k < 12; ++k) {
    plain.step(k * dt);
    touching.step(k * dt);
  }
  EXPECT_TRUE(touching.contactState().contacts.empty());
  EXPECT_TRUE(sameBytes(plain.store().position(), touching.store().position()));
  EXPECT_TRUE(sameBytes(plain.store().velocity(), touching.store().velocity()));
  EXPECT_TRUE(sameBytes(plain.store().p(), touching.store().p()));
  const solids::RigidBodyState &a = plain.bodies()[0].state, &b = touching.bodies()[0].state;
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs());
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.angularVelocity, b.angularVelocity);
  EXPECT_EQ(touching.loads()[0].contactForce, Vector3d::Zero());
  EXPECT_LT(b.velocity.y(), 0.0) << "it sinks";
}

TEST(CoupledContact, ASceneOfOtherBodiesIsAnError)
{
  test::SphereInBox o;
  const test::CoupledCase c = test::buildSphereInBox(o);
  const solids::ContactParameters law{0.5, 1e-3, 0.3};
  const auto message = [&](solids::DemScene scene) {
    try {
      Solver s(parallel::Exec::cpu(), c.settings, c.store, c.bodies, o.gravity, 0.0, std::move(scene));
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  solids::DemScene renamed = sphereScene(o, c, law);
  renamed.bodies[0].name = "other";
  EXPECT_NE(message(renamed).find("'other' there and 'ball' here"), std::string::npos) << message(renamed);
  solids::DemScene heavier = sphereScene(o, c, law);
  heavier.bodies[0].mass *= 2;
  EXPECT_NE(message(heavier).find("body 'ball' has mass"), std::string::npos) << message(heavier);
  solids::DemScene two = sphereScene(o, c, law);
  two.bodies.push_back(two.bodies[0]);
  EXPECT_NE(message(two).find("2 bodies for 1"), std::string::npos) << message(two);
}
