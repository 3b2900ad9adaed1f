// <time>/contacts (libraries/solids ContactState.hpp): a DEM run restarted from the bodies'
// states and the contact state it wrote continues bit for bit while a body touches (a cube
// sticking on an incline, its tangential spring holding m g sin a, and a sphere resting on
// it, held by rolling friction), where a restart without it (springs at zero, no previous loads) departs; the reader's
// errors name the file and line.
#include "DemSceneSupport.hpp"
#include "core/Error.hpp"
#include "geometry/PolyhedronBuilders.hpp"
#include "geometry/Sphere.hpp"
#include "solids/ContactState.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>

namespace gcsph::solids {
namespace {

using Eigen::Vector3d;
namespace fs = std::filesystem;

constexpr double side = 1e-2, radius = 3e-3;

DemScene inclineScene()
{
  DemScene scene;
  ContactParameters p{0.5, 1e-3, 0.3};
  p.rollingFriction = 0.02; // the ball's rolling spring holds it on the cube
  scene.contact = ContactSettings::uniform(p);
  const double a = 10.0 * std::numbers::pi / 180.0;
  scene.gravity = 9.81 * Vector3d(std::sin(a), -std::cos(a), 0);
  scene.walls = contactWalls(test::boxWithWalls({-1, 0, -1}, {1, 1, 1}, {2}));
  scene.bodies = {test::demBody("cube", geometry::cuboid(Vector3d::Constant(side)), 2500),
                  test::demBody("ball", geometry::Sphere({0, 0, 0}, radius), 1000)};
  return scene;
}

std::vector<RigidBodyState> start()
{
  return {test::at({0, 0.5 * side, 0}), test::at({0, side + radius, 0})};
}

bool sameStates(const DemState& a, const DemState& b)
{
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const RigidBodyState &x = a.bodies[i], &y = b.bodies[i];
    if (x.position != y.position || x.velocity != y.velocity || x.angularVelocity != y.angularVelocity ||
        x.orientation.coeffs() != y.orientation.coeffs())
      return false;
  }
  return true;
}

fs::path scratch(const std::string& name)
{
  const fs::path dir = fs::temp_directory_path() / ("gcsphContactStateTest_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(ContactState, RestartWhileTouchingContinuesBitForBit)
{
  const DemScene scene = inclineScene();
  DemStepper dem(scene);
  DemState s = dem.start(start());
  dem.advance(s, 0.03);
  ASSERT_GE(s.history.size(), 2u) << "the cube on the floor and the ball on the cube touch";
  bool loaded = false, rolling = false;
  for (const auto& h : s.history) {
    loaded = loaded || h.spring.norm() > 0.0;
    rolling = rolling || h.rolling.norm() > 0.0;
  }
  ASSERT_TRUE(loaded) << "the springs hold the bodies on the slope";
  ASSERT_TRUE(rolling) << "and the rolling springs";
  const fs::path dir = scratch("restart");
  writeContactState(contactStatePath(dir), scene, s, "0.03");

  DemStepper again(scene); // a new stepper: no broad phase built, as a new run
  DemState r = again.start(s.bodies, s.time);
  EXPECT_FALSE(r.contacts.empty());
  ASSERT_TRUE(restoreContactState(dir, scene, r));
  EXPECT_TRUE(r.contacts.empty()) << "start()'s records, evaluated with new springs, are dropped";
  ASSERT_EQ(r.history.size(), s.history.size());
  for (std::size_t k = 0; k < s.history.size(); ++k) {
    EXPECT_EQ(r.history[k].key, s.history[k].key);
    EXPECT_EQ(r.history[k].spring, s.history[k].spring) << k;
    EXPECT_EQ(r.history[k].rolling, s.history[k].rolling) << k;
  }
  EXPECT_EQ(r.previousSubstep, s.previousSubstep);

  DemStepper fresh(scene); // and the restart without the contact state
  DemState f = fresh.start(s.bodies, s.time);
  for (int k = 0; k < 20; ++k) {
    dem.advance(s, 1e-3);
    again.advance(r, 1e-3);
    fresh.advance(f, 1e-3);
  }
  EXPECT_TRUE(sameStates(s, r)) << "the restart from <time>/contacts continues bit for bit";
  EXPECT_FALSE(sameStates(s, f)) << "a restart without it departs (so that the check above can fail)";
  EXPECT_FALSE(restoreContactState(scratch("none"), scene, f)) << "no file: nothing read";
}

void expectReadError(const std::string& edit, const std::string& replacement, const std::string& fragment)
{
  const DemScene scene = inclineScene();
  DemStepper dem(scene);
  DemState s = dem.start(start());
  dem.advance(s, 0.01);
  const fs::path dir = scratch("errors");
  const fs::path file = contactStatePath(dir);
  writeContactState(file, scene, s, "0.01");
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  std::string t = text.str();
  const auto at = t.find(edit);
  ASSERT_NE(at, std::string::npos) << edit << " in\n" << t;
  t.replace(at, edit.size(), replacement);
  std::ofstream(file) << t;
  DemState r = dem.start(s.bodies, s.time);
  try {
    readContactState(file, scene, r);
    ADD_FAILURE() << "no error for " << replacement;
  } catch (const core::FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("contacts:"), std::string::npos) << "file:line in " << e.what();
  }
}

TEST(ContactState, BadFilesAreErrorsNamingFileAndLine)
{
  expectReadError("    ball\n", "    bal\n", "body 'bal' where the case's body 1 is 'ball'");
  expectReadError("        wall            yMin;", "        wall            yMax;", "no contact wall 'yMax'");
  expectReadError("        wall            yMin;", "        wall yMin; first cube;", "needs one of `first` (a body) or `wall`");
  expectReadError("        second          cube;", "        second          box;", "no body 'box'");
  expectReadError("previousSubstep", "previousSubstep -1; dummy", "unknown");
  expectReadError("        features        (", "        features        (0.5 ", "two integers");
  expectReadError("previousSubstep 5e-05;", "previousSubstep -5e-05;", "previousSubstep must be zero or positive");
  expectReadError("previousSubstep 5e-05;", "previousSubstep nan;", "is not a finite number");
  expectReadError("        force           (", "        force           (1 ", "force");
}

} // namespace
} // namespace gcsph::solids
