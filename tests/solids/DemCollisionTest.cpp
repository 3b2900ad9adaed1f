// Head-on collisions in pure DEM (libraries/solids DemStepper.hpp, ContactLaw.hpp): sphere
// against sphere (unequal sizes and densities) and sphere against a wall, for e = 0.1, 0.3,
// 0.5, 0.7, 0.9 and several phases of the first touch within a sub-step. The measured
// restitution (rebound over approach speed) is within 2 % of the set value and the contact
// duration (the overlap's zero crossings, interpolated between sub-steps) within 5 % of the
// set contact time. The same for a cube and the ring (12 contacts sharing the pair's spring)
// landing face down; Hertz's law (restitution at two speeds, the contact time, the resting
// overlap). Also: the impulse advance() reports equals the momentum change, the
// contact log's rows name the pair, and the scene of a case (solidsDict, domain) with the
// stepper's errors.
#include "DemSceneSupport.hpp"
#include "core/Error.hpp"
#include "geometry/CompoundBuilders.hpp"
#include "geometry/PolyhedronBuilders.hpp"
#include "geometry/Sphere.hpp"
#include "solids/ContactLogRows.hpp"
#include "solids/SolidsDict.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <string>

namespace gcsph::solids {
namespace {

using Eigen::Vector3d;

struct Collision {
  double restitution = 0.0;
  double duration = 0.0;
};

// Runs sub-step by sub-step while overlap(state) goes positive and back; the touch begins
// `phase` of a sub-step after a sub-step's positions.
template <class Overlap, class Rebound>
Collision collide(DemStepper& dem, DemState s, Overlap overlap, Rebound rebound, double approach)
{
  const double h = dem.substep();
  double previous = overlap(s), onset = -1.0, end = -1.0;
  for (int k = 0; k < 400 && end < 0.0; ++k) {
    const double t0 = s.time;
    dem.advance(s, h);
    const double now = overlap(s);
    if (onset < 0.0 && previous <= 0.0 && now > 0.0)
      onset = t0 + h * previous / (previous - now);
    if (onset >= 0.0 && previous > 0.0 && now <= 0.0)
      end = t0 + h * previous / (previous - now);
    previous = now;
  }
  EXPECT_GE(onset, 0.0) << "no touch";
  EXPECT_GE(end, 0.0) << "no separation";
  // A few more sub-steps apart: the rebound is free flight.
  for (int k = 0; k < 5; ++k)
    dem.advance(s, h);
  return {rebound(s) / approach, end - onset};
}

// The collisions' checks against the law's e and t_c (2 % and 5 %) and their worst errors.
struct CollisionErrors {
  double tc = 0.0;
  double worstE = 0.0, worstT = 0.0;

  void check(const Collision& c, double e, const std::string& what)
  {
    EXPECT_NEAR(c.restitution / e, 1.0, 0.02) << what;
    EXPECT_NEAR(c.duration / tc, 1.0, 0.05) << what;
    worstE = std::max(worstE, std::abs(c.restitution / e - 1.0));
    worstT = std::max(worstT, std::abs(c.duration / tc - 1.0));
  }
  void print(const char* label) const
  {
    std::printf("%s: worst restitution error %.3g %%, worst contact-time error %.3g %%\n", label, 100 * worstE,
                100 * worstT);
  }
};

std::string eAndPhase(double e, double phase)
{
  return "e " + std::to_string(e) + " phase " + std::to_string(phase);
}

ContactSettings settings(double e, double tc)
{
  const ContactParameters p{e, tc, 0.3}; // e, t_c, mu
  return ContactSettings::uniform(p);
}

TEST(DemCollision, SphereOnSphereRestitutionAndContactTime)
{
  const double tc = 1e-4, v = 0.1, ra = 1e-3, rb = 1.5e-3;
  CollisionErrors errors{tc};
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9})
    for (double phase : {0.0, 0.3, 0.6, 0.9}) {
      DemScene scene;
      scene.contact = settings(e, tc);
      scene.bodies = {test::demBody("a", geometry::Sphere({0, 0, 0}, ra), 2500),
                      test::demBody("b", geometry::Sphere({0, 0, 0}, rb), 1000)};
      DemStepper dem(scene);
      const double gap = v * dem.substep() * (3.0 + phase);
      DemState s =
          dem.start({test::at({0, 0, 0}, Eigen::Quaterniond::Identity(), {v, 0, 0}), test::at({ra + rb + gap, 0, 0})});
      const Collision c = collide(
          dem, s, [&](const DemState& x) { return ra + rb - (x.bodies[1].position - x.bodies[0].position).norm(); },
          [](const DemState& x) { return x.bodies[1].velocity.x() - x.bodies[0].velocity.x(); }, v);
      errors.check(c, e, eAndPhase(e, phase));
    }
  errors.print("sphere-sphere");
}

TEST(DemCollision, SphereOnWallRestitutionAndContactTime)
{
  const double tc = 2e-4, v = 0.05, r = 2e-3;
  CollisionErrors errors{tc};
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9})
    for (double phase : {0.0, 0.45, 0.8}) {
      DemScene scene;
      scene.contact = settings(e, tc);
      scene.walls = contactWalls(test::boxWithWalls({0, 0, 0}, {0.1, 0.1, 0.1}, {2})); // the floor yMin
      scene.bodies = {test::demBody("ball", geometry::Sphere({0, 0, 0}, r), 7800)};
      DemStepper dem(scene);
      const double gap = v * dem.substep() * (2.0 + phase);
      DemState s = dem.start({test::at({0.05, r + gap, 0.05}, Eigen::Quaterniond::Identity(), {0, -v, 0})});
      const Collision c = collide(
          dem, s, [&](const DemState& x) { return r - x.bodies[0].position.y(); },
          [](const DemState& x) { return x.bodies[0].velocity.y(); }, v);
      errors.check(c, e, eAndPhase(e, phase));
    }
  errors.print("sphere-wall");
}

// Hertz's law (ContactLaw.hpp, Hertz): a steel-dense sphere of r = 2 mm on a soft floor (E =
// 1e7 Pa, nu 0.3, impactSpeed 0.1 m/s): the sub-step is t_c(0.1 m/s) / 20; the restitution
// is e within 2 % at the design speed and at a tenth of it (the law's e does not depend on
// the speed); undamped (e = 1) the collision lasts 2.868 (m^2 / (R E*^2 v))^(1/5) within 2 %
// at both speeds; at rest under gravity the sphere sits (m g / k_h)^(2/3) deep within 1 %;
// two spheres (R* = r / 2) rebound with e too.
ContactSettings hertzSettings(double e)
{
  ContactParameters p{e, 1e-3, 0.3}; // contactTime unused by Hertz
  p.hertz = true;
  p.youngsModulus = 1e7;
  p.poissonRatio = 0.3;
  p.impactSpeed = 0.1;
  return ContactSettings::uniform(p);
}

TEST(DemCollision, HertzRestitutionContactTimeAndRestingOverlap)
{
  const double r = 2e-3, Estar = hertzEffectiveModulus(1e7, 0.3);
  double worstE = 0.0, worstT = 0.0;
  for (double e : {0.1, 0.5, 0.9, 1.0})
    for (double v : {0.1, 0.01}) {
      DemScene scene;
      scene.contact = hertzSettings(e);
      scene.walls = contactWalls(test::boxWithWalls({0, 0, 0}, {0.1, 0.1, 0.1}, {2}));
      scene.bodies = {test::demBody("ball", geometry::Sphere({0, 0, 0}, r), 7800)};
      DemStepper dem(scene);
      const double m = scene.bodies[0].mass;
      EXPECT_NEAR(dem.substep(), hertzContactTime(Estar, r, m, 0.1) / 20.0, 1e-15);
      const double gap = v * dem.substep() * 2.4;
      DemState s = dem.start({test::at({0.05, r + gap, 0.05}, Eigen::Quaterniond::Identity(), {0, -v, 0})});
      const Collision c = collide(
          dem, s, [&](const DemState& x) { return r - x.bodies[0].position.y(); },
          [](const DemState& x) { return x.bodies[0].velocity.y(); }, v);
      EXPECT_NEAR(c.restitution / e, 1.0, 0.02) << "e " << e << " v " << v;
      worstE = std::max(worstE, std::abs(c.restitution / e - 1.0));
      if (e == 1.0) {
        const double tc = hertzContactTime(Estar, r, m, v);
        EXPECT_NEAR(c.duration / tc, 1.0, 0.02) << "v " << v;
        worstT = std::max(worstT, std::abs(c.duration / tc - 1.0));
      }
    }
  std::printf("Hertz sphere-wall: worst restitution error %.3g %%, worst contact-time error (e = 1) %.3g %%\n",
              100 * worstE, 100 * worstT);
  // At rest on the floor under gravity.
  DemScene scene;
  scene.contact = hertzSettings(0.5);
  scene.gravity = Vector3d(0, -9.81, 0);
  scene.walls = contactWalls(test::boxWithWalls({0, 0, 0}, {0.1, 0.1, 0.1}, {2}));
  scene.bodies = {test::demBody("ball", geometry::Sphere({0, 0, 0}, r), 7800)};
  DemStepper dem(scene);
  DemState s = dem.start({test::at({0.05, r, 0.05})});
  dem.advance(s, 0.2);
  const double kh = 4.0 / 3.0 * Estar * std::sqrt(r);
  const double expected = std::pow(scene.bodies[0].mass * 9.81 / kh, 2.0 / 3.0);
  const double depth = r - s.bodies[0].position.y();
  std::printf("Hertz sphere at rest: overlap %.6g m, (m g / k_h)^(2/3) = %.6g m (%.3g %%)\n", depth, expected,
              100 * (depth / expected - 1));
  EXPECT_NEAR(depth / expected, 1.0, 0.01);
  EXPECT_LT(s.bodies[0].velocity.norm(), 1e-6);
  // Two equal spheres head on.
  for (double e : {0.3, 0.8}) {
    DemScene pair;
    pair.contact = hertzSettings(e);
    pair.bodies = {test::demBody("a", geometry::Sphere({0, 0, 0}, r), 7800),
                   test::demBody("b", geometry::Sphere({0, 0, 0}, r), 7800)};
    DemStepper d2(pair);
    EXPECT_NEAR(d2.substep(), hertzContactTime(Estar, 0.5 * r, 0.5 * pair.bodies[0].mass, 0.1) / 20.0, 1e-15);
    const double v = 0.05, gap = v * d2.substep() * 3.3;
    DemState p2 = d2.start({test::at({0, 0, 0}, Eigen::Quaterniond::Identity(), {v, 0, 0}), test::at({2 * r + gap, 0, 0})});
    const Collision c = collide(
        d2, p2, [&](const DemState& x) { return 2 * r - (x.bodies[1].position - x.bodies[0].position).norm(); },
        [](const DemState& x) { return x.bodies[1].velocity.x() - x.bodies[0].velocity.x(); }, v);
    EXPECT_NEAR(c.restitution / e, 1.0, 0.02) << "pair e " << e;
  }
}

// Face-down impacts of a cube (one contact, a four-point manifold) and of the ring (12
// contacts sharing the pair's spring) rebound with e and last t_c, as a sphere's do.
TEST(DemCollision, FlatImpactsOfACubeAndARing)
{
  const double tc = 2e-4, v = 0.05;
  const geometry::ConvexPolyhedron cube = geometry::cuboid(Vector3d::Constant(2e-3));
  const geometry::CompoundShape ring = geometry::ring(0.725e-3, 1.45e-3, 1.75e-3);
  // The ring lying flat: its axis (body z) along the world's y.
  const Eigen::Quaterniond flat(Eigen::AngleAxisd(-0.5 * std::numbers::pi, Vector3d::UnitX()));
  const struct {
    const geometry::Shape* shape;
    double halfHeight;
    Eigen::Quaterniond q;
  } bodies[2] = {{&cube, 1e-3, Eigen::Quaterniond::Identity()}, {&ring, 0.875e-3, flat}};
  CollisionErrors errors{tc};
  for (const auto& body : bodies)
    for (double e : {0.1, 0.5, 0.9}) {
      DemScene scene;
      scene.contact = settings(e, tc);
      scene.walls = contactWalls(test::boxWithWalls({-0.1, 0, -0.1}, {0.1, 0.1, 0.1}, {2}));
      scene.bodies = {test::demBody("b", *body.shape, 2500)};
      DemStepper dem(scene);
      const double gap = v * dem.substep() * 2.3;
      DemState s = dem.start({test::at({0, body.halfHeight + gap, 0}, body.q, {0, -v, 0})});
      const double h0 = body.halfHeight;
      const Collision c = collide(
          dem, s, [&](const DemState& x) { return h0 - x.bodies[0].position.y(); },
          [](const DemState& x) { return x.bodies[0].velocity.y(); }, v);
      errors.check(c, e, body.shape->describe() + " e " + std::to_string(e));
      EXPECT_LT(s.bodies[0].angularVelocity.norm(), 1e-9) << "a flat impact must not spin the body";
    }
  errors.print("cube and ring face down");
}

// Without a contact block the bodies pass through each other, in one step per interval.
TEST(DemCollision, WithoutContactBodiesPassThrough)
{
  DemScene scene; // contact.enabled false
  scene.bodies = {test::demBody("a", geometry::Sphere({0, 0, 0}, 1e-3), 2500),
                  test::demBody("b", geometry::Sphere({0, 0, 0}, 1e-3), 2500)};
  DemStepper dem(scene);
  EXPECT_TRUE(std::isinf(dem.substep()));
  DemState s = dem.start({test::at({0, 0, 0}, Eigen::Quaterniond::Identity(), {0.1, 0, 0}), test::at({3e-3, 0, 0})});
  dem.advance(s, 0.05);
  EXPECT_NEAR(s.bodies[0].position.x(), 5e-3, 1e-15);
  EXPECT_EQ(s.bodies[0].velocity.x(), 0.1);
  EXPECT_EQ(s.bodies[1].position.x(), 3e-3);
  EXPECT_TRUE(s.contacts.empty());
}

// advance() returns the contact force averaged over the interval: times dt it is each
// body's momentum change, equal and opposite.
TEST(DemCollision, MeanContactLoadIsTheImpulse)
{
  const double tc = 1e-4, v = 0.1, r = 1e-3;
  DemScene scene;
  scene.contact = settings(0.5, tc);
  scene.bodies = {test::demBody("a", geometry::Sphere({0, 0, 0}, r), 2500),
                  test::demBody("b", geometry::Sphere({0, 0, 0}, r), 2500)};
  DemStepper dem(scene);
  // Off-centre by a tenth of the radius: friction spins them too.
  DemState s = dem.start({test::at({0, 0, 0}, Eigen::Quaterniond::Identity(), {v, 0, 0}),
                          test::at({2 * r + 2 * v * dem.substep(), 0.1 * r, 0})});
  const DemState before = s;
  const double dt = 3.0 * tc;
  const std::vector<DemLoad> mean = dem.advance(s, dt);
  const double m = scene.bodies[0].mass;
  for (int i = 0; i < 2; ++i) {
    const Vector3d dp = m * (s.bodies[i].velocity - before.bodies[i].velocity);
    EXPECT_LT((mean[i].force * dt - dp).norm(), 1e-12 * m * v) << "body " << i;
  }
  // (1 + e) m* v_n with m* = m / 2 and v_n = v cos(asin(0.05)): 0.749 m v, and some friction.
  EXPECT_GT((mean[1].force * dt).norm(), 0.74 * m * v);
  EXPECT_LT((mean[1].force * dt).norm(), 0.80 * m * v);
  EXPECT_LT((mean[0].force + mean[1].force).norm(), 1e-12 * mean[1].force.norm());
  EXPECT_GT(s.bodies[0].angularVelocity.norm(), 0.0);
}

TEST(DemCollision, ContactLogRowsNameThePairAndTheWall)
{
  const double r = 1e-3;
  DemScene scene;
  scene.contact = settings(0.5, 1e-4);
  scene.walls = contactWalls(test::boxWithWalls({0, 0, 0}, {0.01, 0.01, 0.01}, {2}));
  scene.bodies = {test::demBody("low", geometry::Sphere({0, 0, 0}, r), 2500),
                  test::demBody("high", geometry::Sphere({0, 0, 0}, r), 2500)};
  DemStepper dem(scene);
  const DemState s = dem.start({test::at({0.005, r - 1e-6, 0.005}), test::at({0.005, 3 * r - 2e-6, 0.005})});
  const auto rows = contactLogRows(dem.scene(), s, s.time);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].first, "wall:yMin");
  EXPECT_EQ(rows[0].second, "low");
  EXPECT_NEAR(rows[0].overlap, 1e-6, 1e-15);
  EXPECT_GT(rows[0].normalForce, 0.0);
  EXPECT_EQ(rows[0].normal[1], 1.0);
  EXPECT_EQ(rows[1].first, "low");
  EXPECT_EQ(rows[1].second, "high");
  EXPECT_NEAR(rows[1].overlap, 1e-6, 1e-15);
}

// The scene of a case: constant/solidsDict's bodies, materials and gravity, the domain's
// walls; and the stepper's errors.
TEST(DemScene, FromTheCaseAndErrors)
{
  const SolidsDict solids = readSolidsDict(core::Dictionary::parse(R"(
gravity (0 -9.81 0);
bodies
{
    ball  { shape { type sphere; radius 1e-3; } density 2500; position (5e-3 2e-3 5e-3); material glass; }
    block { shape { type cuboid; size (2e-3 2e-3 2e-3); } density 2500; position (5e-3 1e-3 1e-2); motion fixed; }
}
contact
{
    default { restitution 0.5; contactTime 1e-4; }
    pairs { glassWall { materials (glass wall); contactTime 5e-5; } }
}
)",
                                                                   "constant/solidsDict"),
                                           ".");
  const geometry::BoxDomain domain = test::boxWithWalls({0, 0, 0}, {0.02, 0.02, 0.02}, {2});
  const DemScene scene = demScene(solids, domain);
  ASSERT_EQ(scene.bodies.size(), 2u);
  EXPECT_EQ(scene.bodies[0].shape->kind(), ContactShapeKind::sphere);
  EXPECT_EQ(scene.bodies[1].shape->kind(), ContactShapeKind::polyhedra);
  EXPECT_EQ(scene.bodies[1].motion, BodyMotion::fixed);
  EXPECT_EQ(scene.contact.materials[scene.bodies[0].material], "glass");
  EXPECT_EQ(scene.walls.size(), 1u);
  EXPECT_EQ(scene.gravity, Vector3d(0, -9.81, 0));
  // The shortest contact time among the pairs that can meet (glass on the wall) sets it.
  DemStepper dem(scene);
  EXPECT_DOUBLE_EQ(dem.substep(), 5e-5 / 20);
  // A ball dropped from 1 mm above the floor falls and bounces.
  DemState s = dem.start({solids.bodies[0].body.state, solids.bodies[1].body.state});
  dem.advance(s, 0.02);
  EXPECT_LT(s.bodies[0].position.y(), 2e-3);
  EXPECT_EQ(s.bodies[1].position, solids.bodies[1].body.state.position);

  // Without a contact block there is no scene; errors name the body.
  const SolidsDict plain = readSolidsDict(
      core::Dictionary::parse("gravity (0 -9.81 0); bodies { b { shape { type sphere; radius 1; } density 1; "
                              "position (0 0 0); } }",
                              "constant/solidsDict"),
      ".");
  EXPECT_THROW(demScene(plain, domain), core::Error);
  DemScene bad = scene;
  bad.bodies[0].mass = 0.0;
  try {
    DemStepper wrong(bad);
    FAIL() << "a free body without mass must be refused";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'ball'"), std::string::npos) << e.what();
  }
  bad = scene;
  bad.bodies[0].shape.reset();
  EXPECT_THROW(DemStepper{bad}, core::Error);
  EXPECT_THROW(dem.start({solids.bodies[0].body.state}), core::Error);
  EXPECT_THROW(dem.advance(s, 0.0), core::Error);
  EXPECT_THROW(dem.advance(s, 1e-3, std::vector<DemLoad>(3)), core::Error);
}

} // namespace
} // namespace gcsph::solids
