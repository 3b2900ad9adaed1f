// constant/solidsDict (libraries/solids/SolidsDict.hpp): every shape builds with its exact
// mass properties, the orientation, motion and characteristic-length conventions, and
// every bad input is a FatalIOError naming the file, the line and the body.
#include "solids/SolidsDict.hpp"

#include "core/Error.hpp"
#include "core/ScratchFolder.hpp"
#include "geometry/CompoundShape.hpp"
#include "geometry/ConvexPolyhedron.hpp"
#include "geometry/Sphere.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

namespace gcsph::solids {
namespace {

constexpr double pi = std::numbers::pi;
const char* const fileName = "constant/solidsDict";

SolidsDict parse(const std::string& text, const std::filesystem::path& caseRoot = ".")
{
  return readSolidsDict(core::Dictionary::parse(text, fileName), caseRoot);
}

// One body `b` with the given entries, gravity along -y.
std::string oneBody(const std::string& entries)
{
  return "gravity (0 -9.81 0);\nbodies\n{\n    b\n    {\n" + entries + "    }\n}\n";
}

const std::string sphereEntries = "        shape { type sphere; radius 0.5; }\n"
                                  "        density 1250;\n"
                                  "        position (1 2 3);\n";

// The FatalIOError of `text`: its location and message.
core::FatalIOError errorOf(const std::string& text)
{
  try {
    parse(text);
  } catch (const core::FatalIOError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a FatalIOError: " << e.what();
    throw;
  }
  ADD_FAILURE() << "no error for\n" << text;
  throw std::runtime_error("no error");
}

void expectError(const std::string& text, int line, const std::string& fragment)
{
  const core::FatalIOError e = errorOf(text);
  EXPECT_EQ(e.where().file, fileName) << e.what();
  EXPECT_EQ(e.where().line, line) << e.what();
  EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << "expected '" << fragment << "' in\n"
                                                                      << e.what();
}

TEST(SolidsDict, EveryShapeBuildsWithItsExactMassProperties)
{
  const SolidsDict s = parse(R"(
gravity (0 -9.81 0);
bodies
{
    ball     { shape { type sphere; radius 1.25e-3; } density 1250; position (0 0 0); }
    box      { shape { type cuboid; size (1 2 3); } density 2; position (10 0 0); }
    cylinder { shape { type prism; sides 12; radius 1.25e-3; length 1.75e-3; } density 1000; position (20 0 0); }
    tilted   { shape { type prism; sides 6; radius 1; length 2; axis (1 0 0); } density 1; position (30 0 0); }
    wedge    { shape { type trapezoidalPrism; bottomWidth 2; topWidth 1; height 1; length 3; } density 1; position (40 0 0); }
    ring     { shape { type ring; innerRadius 0.725e-3; outerRadius 1.45e-3; height 1.75e-3; } density 1250; position (50 0 0); }
    cross    { shape { type cross; base 2.25e-3; width 0.75e-3; height 1.0e-3; } density 1250; position (60 0 0); }
}
)");
  ASSERT_EQ(s.bodies.size(), 7u);
  EXPECT_EQ(s.gravity, Eigen::Vector3d(0, -9.81, 0));
  const auto& ball = s.bodies[0];
  EXPECT_EQ(ball.body.name, "ball");
  EXPECT_EQ(ball.shapeType, "sphere");
  const double r = 1.25e-3;
  EXPECT_NEAR(ball.body.volume, 4.0 / 3.0 * pi * r * r * r, 1e-20);
  EXPECT_EQ(ball.body.mass, 1250 * ball.body.volume);
  EXPECT_NEAR(ball.body.inertiaBody(1, 1), 0.4 * ball.body.mass * r * r, 1e-22);
  EXPECT_NEAR(ball.projectedArea, pi * r * r, 1e-18);
  EXPECT_EQ(ball.characteristicLength, 2 * r);  // the sphere's diameter
  EXPECT_EQ(ball.body.motion, BodyMotion::free);
  EXPECT_EQ(ball.body.state.orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());

  const auto& box = s.bodies[1];
  EXPECT_NEAR(box.body.volume, 6.0, 1e-12);
  EXPECT_NEAR(box.body.mass, 12.0, 1e-12);
  // I_xx = m (b^2 + c^2) / 12 about the centre.
  EXPECT_NEAR(box.body.inertiaBody(0, 0), 12.0 * (4 + 9) / 12.0, 1e-11);
  EXPECT_NEAR(box.body.inertiaBody(2, 2), 12.0 * (1 + 4) / 12.0, 1e-11);
  EXPECT_NEAR(box.body.inertiaBody(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(box.projectedArea, 1.0 * 3.0, 1e-12);  // the shadow along y
  EXPECT_NEAR(box.characteristicLength, std::sqrt(4 * 3.0 / pi), 1e-12);
  EXPECT_EQ(box.body.state.position, Eigen::Vector3d(10, 0, 0));

  const auto& cylinder = s.bodies[2];
  const double prismVolume = 12 / 2.0 * r * r * std::sin(2 * pi / 12) * 1.75e-3;
  EXPECT_NEAR(cylinder.body.volume, prismVolume, 1e-15 * prismVolume * 1e3);
  EXPECT_TRUE(dynamic_cast<const geometry::ConvexPolyhedron*>(cylinder.shape.get()));
  // Axis along x: the hexagonal prism's length lies along x.
  const auto& tilted = s.bodies[3];
  EXPECT_NEAR(tilted.shape->boundingBox().extent().x(), 2.0, 1e-12);

  const auto& wedge = s.bodies[4];
  EXPECT_NEAR(wedge.body.volume, 1.5 * 1 * 3, 1e-12);
  // The trapezoid's centroid lies below mid-height (the wider side is at y = 0): the
  // body frame's origin is there, not at the shape's origin.
  EXPECT_NEAR(wedge.shapeCentre.y(), (2 * 1 + 1 * 2) / (3.0 * (2 + 1)), 1e-12);

  const auto& ring = s.bodies[5];
  EXPECT_TRUE(dynamic_cast<const geometry::CompoundShape*>(ring.shape.get()));
  const double ringVolume = 12 * 0.5 * std::sin(2 * pi / 12) * (1.45e-3 * 1.45e-3 - 0.725e-3 * 0.725e-3) * 1.75e-3;
  EXPECT_NEAR(ring.body.volume, ringVolume, 1e-9 * ringVolume);
  EXPECT_NEAR(ring.shapeCentre.norm(), 0.0, 1e-15);

  const auto& cross = s.bodies[6];
  EXPECT_NEAR(cross.body.volume, 5 * 2.25e-3 * 0.75e-3 * 1.0e-3, 1e-20);
  // Table 4: the cross's shadow along y is 3 w x b.
  EXPECT_NEAR(cross.projectedArea, 3 * 0.75e-3 * 2.25e-3, 1e-15);
  EXPECT_NEAR(cross.body.mass, 1250 * cross.body.volume, 1e-20);
}

TEST(SolidsDict, OrientationIsAnAxisAndAnAngleInDegrees)
{
  const SolidsDict s = parse(oneBody("        shape { type cuboid; size (1 2 3); }\n"
                                     "        density 1;\n"
                                     "        position (0 0 0);\n"
                                     "        orientation { axis (0 0 2); angle 90; }\n"));
  const auto& b = s.bodies[0];
  const Eigen::Quaterniond expected(std::cos(pi / 4), 0, 0, std::sin(pi / 4));
  EXPECT_NEAR((b.body.state.orientation.coeffs() - expected.coeffs()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(b.body.state.orientation.norm(), 1.0, 1e-15);
  // Turned by 90 degrees about z, the cuboid's 1 m edge points along y: its shadow along
  // gravity is now 2 x 3.
  EXPECT_NEAR(b.projectedArea, 6.0, 1e-12);
  // The inertia stays in the body frame.
  EXPECT_NEAR(b.body.inertiaBody(0, 0), (4 + 9) / 12.0 * 6.0, 1e-11);
}

TEST(SolidsDict, MotionFreeFixedPrescribedAndItsTable)
{
  auto body = [](const std::string& extra) { return parse(oneBody(sphereEntries + extra)).bodies[0].body; };
  const RigidBody fixed = body("        motion fixed;\n");
  EXPECT_EQ(fixed.motion, BodyMotion::fixed);
  EXPECT_TRUE(fixed.state.velocity.isZero(0.0));

  const RigidBody constant = body("        motion prescribed;\n        velocity (0 -0.1 0);\n"
                                  "        angularVelocity (0 0 2);\n");
  EXPECT_EQ(constant.motion, BodyMotion::prescribed);
  ASSERT_EQ(constant.prescribed.times.size(), 1u);
  EXPECT_EQ(prescribedAt(constant.prescribed, 5.0, "b").velocity, Eigen::Vector3d(0, -0.1, 0));
  EXPECT_EQ(constant.state.angularVelocity, Eigen::Vector3d(0, 0, 2));

  const RigidBody table = body("        motion { type prescribed; times (0 1); velocity ((0 0 0) (0 -2 0)); "
                               "angularVelocity ((0 0 0) (0 0 4)); }\n");
  EXPECT_EQ(table.motion, BodyMotion::prescribed);
  ASSERT_EQ(table.prescribed.times.size(), 2u);
  EXPECT_EQ(prescribedAt(table.prescribed, 0.5, "b").velocity, Eigen::Vector3d(0, -1, 0));
  EXPECT_TRUE(table.state.velocity.isZero(0.0));  // the table at t = 0

  const RigidBody free = body("        velocity (1 0 0);\n");
  EXPECT_EQ(free.motion, BodyMotion::free);
  EXPECT_EQ(free.state.velocity, Eigen::Vector3d(1, 0, 0));
  EXPECT_TRUE(free.planeNormal.isZero(0.0));

  // planarMotion: the plane's normal, made unit; velocity in the plane, angular velocity along it.
  const RigidBody planar = body("        velocity (1 0 0);\n        angularVelocity (0 0 3);\n"
                                "        planarMotion (0 0 2);\n");
  EXPECT_EQ(planar.planeNormal, Eigen::Vector3d(0, 0, 1));
  const std::string at = sphereEntries; // lines 6-8; the entry below is line 9
  expectError(oneBody(at + "        planarMotion (0 0 1);\n        motion fixed;\n"), 9,
              "planarMotion constrains a free body; this one is fixed");
  expectError(oneBody(at + "        planarMotion (0 0 1);\n        motion { type prescribed; times (0 1); "
                           "velocity ((0 0 0) (0 -1 0)); angularVelocity ((0 0 0) (0 0 0)); }\n"),
              9, "planarMotion constrains a free body; this one is prescribed");
  expectError(oneBody(at + "        planarMotion (0 0 0);\n"), 9, "finite, non-zero normal");
  expectError(oneBody(at + "        planarMotion (0 0 1);\n        velocity (0 0.1 0.1);\n"), 9,
              "the initial velocity has a component along the planarMotion normal");
  expectError(oneBody(at + "        planarMotion (0 0 1);\n        angularVelocity (1 0 0);\n"), 9,
              "the initial angular velocity is not along the planarMotion normal");
}

TEST(SolidsDict, CharacteristicLengthAndProjectedAreaDirection)
{
  const auto b = parse(oneBody("        shape { type cuboid; size (1 2 3); }\n        density 1;\n"
                               "        position (0 0 0);\n        characteristicLength 0.25;\n"
                               "        projectedAreaDirection (1 0 0);\n"))
                     .bodies[0];
  EXPECT_EQ(b.characteristicLength, 0.25);
  EXPECT_NEAR(b.projectedArea, 6.0, 1e-12);  // the shadow along x: 2 x 3
  // Without gravity the direction must be given.
  expectError("gravity (0 0 0);\nbodies\n{\n    b\n    {\n" + sphereEntries + "    }\n}\n", 4,
              "gravity is zero, so give projectedAreaDirection");
}

TEST(SolidsDict, SettingsAreRecorded)
{
  const SolidsDict s = parse(oneBody(sphereEntries));
  bool density = false, motion = false;
  for (const auto& row : s.settings) {
    density = density || (row.key == "bodies/b/density" && row.value == "1250" && !row.isDefault);
    motion = motion || (row.key == "bodies/b/motion" && row.value == "free" && row.isDefault);
  }
  EXPECT_TRUE(density);
  EXPECT_TRUE(motion);
}

// Lines: 1 gravity, 2 bodies, 3 {, 4 b, 5 {, 6 shape, 7 density, 8 position, 9 extra.
TEST(SolidsDict, BadInputNamesTheFileLineAndBody)
{
  expectError(oneBody(sphereEntries + "        densty 3;\n"), 9, "did you mean 'density'?");
  expectError(oneBody("        shape { type sphere; radius 0.5; }\n        position (1 2 3);\n"), 4,
              "'bodies/b/density'");
  expectError(oneBody("        shape { type sphere; radius 0.5; }\n        density heavy;\n        position (0 0 0);\n"), 7,
              "expected a number");
  expectError(oneBody("        shape { type sphere; radius 0.5; }\n        density -1250;\n        position (0 0 0);\n"),
              7, "body 'b': density must be positive, got -1250");
  expectError(oneBody("        shape { type sphere; radius 0.5; }\n        density nan;\n        position (0 0 0);\n"), 7,
              "nan");
  expectError(oneBody("        shape { type sphere; radius 0; }\n        density 1;\n        position (0 0 0);\n"), 6,
              "body 'b': radius must be positive, got 0");
  expectError(oneBody("        shape { type spere; radius 1; }\n        density 1;\n        position (0 0 0);\n"), 6,
              "did you mean 'sphere'?");
  expectError(oneBody("        shape { type sphere; radius 1; size (1 1 1); }\n        density 1;\n"
                      "        position (0 0 0);\n"),
              6, "unknown keyword");
  expectError(oneBody("        shape { type cuboid; size (1 0 1); }\n        density 1;\n        position (0 0 0);\n"), 6,
              "every edge of size must be positive");
  expectError(oneBody("        shape { type ring; innerRadius 2; outerRadius 1; height 1; }\n        density 1;\n"
                      "        position (0 0 0);\n"),
              6, "outerRadius 1 must exceed innerRadius 2");
  expectError(oneBody("        shape { type prism; sides 2; radius 1; length 1; }\n        density 1;\n"
                      "        position (0 0 0);\n"),
              6, "at least 3 sides");
  expectError(oneBody(sphereEntries + "        orientation { axis (0 0 0); angle 10; }\n"), 9,
              "the rotation axis must not be zero");
  expectError(oneBody(sphereEntries + "        motion fixed;\n        velocity (0 1 0);\n"), 10,
              "a fixed body cannot have a non-zero velocity");
  expectError(oneBody(sphereEntries + "        motion { type prescribed; times (0 0); velocity ((0 0 0) (1 0 0)); "
                                      "angularVelocity ((0 0 0) (0 0 0)); }\n"),
              9, "times must strictly increase");
  expectError(oneBody(sphereEntries + "        motion { type prescribed; times (0 1); velocity ((0 0 0)); "
                                      "angularVelocity ((0 0 0) (0 0 0)); }\n"),
              9, "body 'b': 1 velocity values for 2 times");
  expectError(oneBody(sphereEntries + "        motion { type prescribed; times (0); velocity ((0 0)); "
                                      "angularVelocity ((0 0 0)); }\n"),
              9, "bodies/b/motion/velocity");
  expectError(oneBody(sphereEntries + "        velocity (1 0 0);\n"
                                      "        motion { type prescribed; times (0); velocity ((0 0 0)); "
                                      "angularVelocity ((0 0 0)); }\n"),
              9, "takes the velocity and angular velocity from the table");
  expectError(oneBody(sphereEntries + "        motion { type fixed; times (0); }\n"), 9, "unknown keyword");
  expectError(oneBody(sphereEntries + "        characteristicLength -1;\n"), 9,
              "characteristicLength must be positive");
  expectError(oneBody(sphereEntries + "        motion drifting;\n"), 9, "expected one of 'free', 'fixed', 'prescribed'");
  // A body named twice: the reader's duplicate entry, at the second one.
  expectError("gravity (0 -9.81 0);\nbodies\n{\n    b { " + std::string("shape { type sphere; radius 1; } density 1; "
                                                             "position (0 0 0); }\n") +
                  "    b { shape { type sphere; radius 1; } density 1; position (5 0 0); }\n}\n",
              5, "duplicate entry");
  expectError("bodies\n{\n    b { shape { type sphere; radius 1; } density 1; position (0 0 0); }\n}\n", 0, "gravity");
  expectError("gravity (0 -9.81 0);\nbodies\n{\n}\n", 2, "no body");
  expectError("gravity (0 -9.81 0);\ngravty 1;\nbodies\n{\n}\n", 2, "did you mean 'gravity'?");
}

TEST(SolidsDict, MeshShapes)
{
  test::ScratchFolder scratch;
  const auto root = scratch.makeCase();
  const std::string text = oneBody("        shape { type mesh; file \"constant/triSurface/cube.stl\"; scale 1e-3; }\n"
                                   "        density 1000;\n        position (0 0 0);\n");
#if defined(GCSPH_HAVE_ASSIMP)
  // A missing file is named, at the file entry.
  try {
    parse(text, root);
    FAIL() << "no error";
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().line, 6);
    EXPECT_NE(std::string(e.what()).find("cube.stl"), std::string::npos) << e.what();
  }
  // A 2 mm cube (a file in millimetres), 12 triangles, outward.
  std::filesystem::create_directories(root / "constant/triSurface");
  {
    std::ofstream os(root / "constant/triSurface/cube.stl");
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    const auto v = [](int k) { return Eigen::Vector3d(k & 1 ? 2 : 0, k & 2 ? 2 : 0, k & 4 ? 2 : 0); };
    os << "solid cube\n";
    for (const auto& q : quads)
      for (const auto& t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
        os << " facet normal 0 0 0\n  outer loop\n";
        for (int k : t) os << "   vertex " << v(k).x() << " " << v(k).y() << " " << v(k).z() << "\n";
        os << "  endloop\n endfacet\n";
      }
    os << "endsolid cube\n";
  }
  const auto b = parse(text, root).bodies[0];
  EXPECT_EQ(b.shapeType, "mesh");
  EXPECT_NEAR(b.body.volume, 8e-9, 1e-15);
  EXPECT_NEAR((b.shapeCentre - Eigen::Vector3d(1e-3, 1e-3, 1e-3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(b.projectedArea, 4e-6, 1e-12);
  EXPECT_NEAR(b.characteristicLength, std::sqrt(4 * 4e-6 / pi), 1e-9);
#else
  try {
    parse(text, root);
    FAIL() << "no error";
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().line, 6);
    EXPECT_NE(std::string(e.what()).find("has no assimp"), std::string::npos) << e.what();
  }
#endif
}

// The annotated example etc/solidsDict reads, every shape and motion in it.
TEST(SolidsDict, TheAnnotatedExampleReads)
{
  const SolidsDict s =
      readSolidsDict(core::Dictionary::read(std::filesystem::path(GCSPH_SOURCE_DIR) / "etc/solidsDict"), ".");
  ASSERT_EQ(s.bodies.size(), 6u);
  EXPECT_EQ(s.bodies[1].shapeType, "prism");
  EXPECT_EQ(s.bodies[2].characteristicLength, 2.9e-3);
  EXPECT_EQ(s.bodies[4].body.motion, BodyMotion::fixed);
  EXPECT_EQ(s.bodies[5].body.motion, BodyMotion::prescribed);
  EXPECT_EQ(prescribedAt(s.bodies[5].body.prescribed, 2.0, "lid").angularVelocity, Eigen::Vector3d(0, 0, 1));
  // Table 4: the ring's and the cross's projected areas are 1.009 and 1.031 times the sphere's.
  const double sphere = s.bodies[0].projectedArea;
  EXPECT_NEAR(s.bodies[3].projectedArea / sphere, 1.031, 5e-4);
}

TEST(SolidsDict, ReadFromTheCase)
{
  test::ScratchFolder scratch;
  const auto root = scratch.makeCase();
  const core::CaseDirectory caseDir(root);
  EXPECT_THROW(readSolidsDict(caseDir), core::Error);
  {
    std::ofstream os(root / "constant/solidsDict");
    os << oneBody(sphereEntries);
  }
  const SolidsDict s = readSolidsDict(caseDir);
  EXPECT_EQ(s.file, (root / "constant/solidsDict").string());
  EXPECT_EQ(s.bodies[0].where.file, s.file);
  EXPECT_EQ(s.bodies[0].where.line, 4);
}

}  // namespace
}  // namespace gcsph::solids
