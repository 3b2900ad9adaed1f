// <time>/solids (libraries/solids/SolidsState.hpp): a written state reads back bitwise
// (restarts continue exactly), and every defect of a file is named with file, line and body.
#include "solids/SolidsState.hpp"

#include "core/Error.hpp"
#include "core/ScratchFolder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <string>

namespace gcsph::solids {
namespace {

std::string readText(const std::filesystem::path& p)
{
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeText(const std::filesystem::path& p, const std::string& text)
{
  std::ofstream(p, std::ios::binary) << text;
}

// Values with every digit significant: thirds, pi, tiny and huge magnitudes, negative zero.
std::vector<BodyRecord> awkwardBodies()
{
  BodyRecord a;
  a.body.name = "sphere";
  a.body.motion = BodyMotion::free;
  a.body.density = 1250.0 / 3.0;
  a.body.volume = 4.0 / 3.0 * std::numbers::pi * 1.25e-9;
  a.body.mass = a.body.density * a.body.volume;
  a.body.inertiaBody << 1.0 / 3.0, 1e-20, -2e-19, 1e-20, 2.0 / 7.0, 3e-21, -2e-19, 3e-21, 0.1;
  a.body.state.position = {std::numbers::pi * 1e-3, -1.0 / 3.0, 123456.789012345678};
  a.body.state.orientation = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.1).normalized();
  a.body.state.velocity = {-0.0, 1e-300, -2.2250738585072014e-308};
  a.body.state.angularVelocity = {1e300, -7.0 / 9.0, 0.1};
  a.loads.pressureForce = {0.1, 0.2, 0.3};
  a.loads.viscousForce = {-1.0 / 3.0, 0, 1e-17};
  a.loads.contactForce = {5, 6, 7};
  a.loads.gravityForce = {0, -9.81 * a.body.mass, 0};
  a.loads.pressureMoment = {1e-12, -1e-13, std::numbers::e};
  a.loads.viscousMoment = {8, 9, 10};
  a.loads.contactMoment = {-11, 12, -13};
  a.projectedArea = std::numbers::pi * 1.5625e-6;
  a.characteristicLength = 2.5e-3;
  a.body.planeNormal = {0.6, 0.0, 0.8}; // planarMotion (PlanarConstraint.hpp)

  BodyRecord b;
  b.body.name = "lid";
  b.body.motion = BodyMotion::prescribed;
  b.body.density = 7800;
  b.body.volume = 0.1 * 0.2 * 0.3;
  b.body.mass = b.body.density * b.body.volume;
  b.body.inertiaBody = Eigen::Vector3d(1.0 / 3.0, 0.5, 0.7).asDiagonal();
  b.body.prescribed.times = {0.0, 0.1, 1.0 / 3.0};
  b.body.prescribed.velocity = {{0, 0, 0}, {0, -1.0 / 3.0, 0}, {0.1, 0.2, 0.3}};
  b.body.prescribed.angularVelocity = {{0, 0, 0}, {0, 0, 1e-5}, {0, 0, std::numbers::pi}};
  b.projectedArea = 0.06;
  b.characteristicLength = std::sqrt(4 * 0.06 / std::numbers::pi);

  BodyRecord c = a;
  c.body.name = "anchor";
  c.body.motion = BodyMotion::fixed;
  c.body.planeNormal.setZero();
  return {a, b, c};
}

void expectBitwiseEqual(const BodyRecord& x, const BodyRecord& y)
{
  const auto same = [](double p, double q) { return std::signbit(p) == std::signbit(q) && p == q; };
  EXPECT_EQ(x.body.name, y.body.name);
  EXPECT_EQ(x.body.motion, y.body.motion);
  EXPECT_TRUE(same(x.body.density, y.body.density));
  EXPECT_TRUE(same(x.body.volume, y.body.volume));
  EXPECT_TRUE(same(x.body.mass, y.body.mass));
  for (int k = 0; k < 9; ++k) EXPECT_TRUE(same(x.body.inertiaBody(k / 3, k % 3), y.body.inertiaBody(k / 3, k % 3)));
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(same(x.body.state.position[k], y.body.state.position[k]));
    EXPECT_TRUE(same(x.body.state.velocity[k], y.body.state.velocity[k])) << k;
    EXPECT_TRUE(same(x.body.state.angularVelocity[k], y.body.state.angularVelocity[k]));
    EXPECT_TRUE(same(x.loads.pressureForce[k], y.loads.pressureForce[k]));
    EXPECT_TRUE(same(x.loads.viscousForce[k], y.loads.viscousForce[k]));
    EXPECT_TRUE(same(x.loads.contactForce[k], y.loads.contactForce[k]));
    EXPECT_TRUE(same(x.loads.gravityForce[k], y.loads.gravityForce[k]));
    EXPECT_TRUE(same(x.loads.pressureMoment[k], y.loads.pressureMoment[k]));
    EXPECT_TRUE(same(x.loads.viscousMoment[k], y.loads.viscousMoment[k]));
    EXPECT_TRUE(same(x.loads.contactMoment[k], y.loads.contactMoment[k]));
  }
  for (int k = 0; k < 4; ++k)
    EXPECT_TRUE(same(x.body.state.orientation.coeffs()[k], y.body.state.orientation.coeffs()[k])) << k;
  EXPECT_TRUE(same(x.projectedArea, y.projectedArea));
  EXPECT_TRUE(same(x.characteristicLength, y.characteristicLength));
  EXPECT_EQ(x.body.prescribed.times, y.body.prescribed.times);
  EXPECT_EQ(x.body.prescribed.velocity, y.body.prescribed.velocity);
  EXPECT_EQ(x.body.prescribed.angularVelocity, y.body.prescribed.angularVelocity);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(same(x.body.planeNormal[k], y.body.planeNormal[k])) << k;
}

TEST(SolidsState, RoundTripIsBitwise)
{
  test::ScratchFolder scratch;
  const auto file = solidsStatePath(scratch.path());
  EXPECT_EQ(file, scratch.path() / "solids");
  const auto bodies = awkwardBodies();
  writeSolidsState(file, bodies, "0.25");
  const auto read = readSolidsState(file);
  ASSERT_EQ(read.size(), bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) expectBitwiseEqual(bodies[b], read[b]);
  // Written again, the same text: nothing drifts over restarts.
  const std::string first = readText(file);
  writeSolidsState(file, read, "0.25");
  EXPECT_EQ(readText(file), first);
  EXPECT_NE(first.find("location        \"0.25\";"), std::string::npos) << first;
  EXPECT_NE(first.find("object          solids;"), std::string::npos);
  // No leftover temporary beside it.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(scratch.path())) ++files;
  EXPECT_EQ(files, 1);
}

TEST(SolidsState, WritingRejectsWhatCannotBeReadBack)
{
  test::ScratchFolder scratch;
  auto bodies = awkwardBodies();
  bodies[0].body.state.velocity.x() = std::nan("");
  EXPECT_THROW(writeSolidsState(scratch.path() / "solids", bodies, "0"), core::Error);
  bodies = awkwardBodies();
  bodies[1].body.name = "two words";
  EXPECT_THROW(writeSolidsState(scratch.path() / "solids", bodies, "0"), core::Error);
  bodies = awkwardBodies();
  bodies[1].body.name = bodies[0].body.name;
  EXPECT_THROW(writeSolidsState(scratch.path() / "solids", bodies, "0"), core::Error);
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "solids"));
}

// Edits the written file of awkwardBodies (replacing `from` in the first body by `to`),
// reads it, and expects a FatalIOError at a line of that body naming it and `fragment`.
class SolidsStateRejects : public ::testing::Test {
protected:
  void SetUp() override { writeSolidsState(file(), awkwardBodies(), "0"); }
  std::filesystem::path file() const { return scratch_.path() / "solids"; }
  void replaceLine(const std::string& keyword, const std::string& value)
  {
    std::string text = readText(file());
    const std::regex line("(\\n        " + keyword + " +)[^;]*;");
    ASSERT_TRUE(std::regex_search(text, line)) << keyword;
    std::smatch m;
    std::regex_search(text, m, line);
    text = m.prefix().str() + m[1].str() + value + ";" + m.suffix().str();
    writeText(file(), text);
  }
  void expectError(const std::string& fragment, const std::string& body = "sphere")
  {
    try {
      readSolidsState(file());
      FAIL() << "no error, expected " << fragment;
    } catch (const core::FatalIOError& e) {
      EXPECT_EQ(e.where().file, file().string());
      EXPECT_GT(e.where().line, 0) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(body), std::string::npos) << e.what();
    }
  }
  test::ScratchFolder scratch_;
};

TEST_F(SolidsStateRejects, NonUnitQuaternion)
{
  replaceLine("orientation", "(1 0 0 0.1)");
  expectError("must be a unit quaternion");
}

TEST_F(SolidsStateRejects, NearlyUnitQuaternionIsRenormalised)
{
  replaceLine("orientation", "(0.6000000001 0.8 0 0)");
  const auto read = readSolidsState(file());
  EXPECT_NEAR(read[0].body.state.orientation.norm(), 1.0, 2e-16);
  EXPECT_NEAR(read[0].body.state.orientation.w(), 0.6, 1e-9);
}

TEST_F(SolidsStateRejects, NonPositiveMassAndDensity)
{
  replaceLine("mass", "-1");
  expectError("mass must be positive, got -1");
  SetUp();
  replaceLine("density", "0");
  expectError("density must be positive, got 0");
}

TEST_F(SolidsStateRejects, MassOtherThanDensityTimesVolume)
{
  replaceLine("mass", "1e-5");
  expectError("is not density * volume");
}

TEST_F(SolidsStateRejects, AsymmetricOrIndefiniteInertia)
{
  replaceLine("inertia", "(1 0.5 0 0 1 0 0 0 1)");
  expectError("must be symmetric");
  SetUp();
  replaceLine("inertia", "(1 0 0 0 1 0 0 0 -1)");
  expectError("must be positive definite");
  SetUp();
  replaceLine("inertia", "(1 2 3)");
  expectError("inertia needs 9 numbers, found 3");
}

TEST_F(SolidsStateRejects, UnknownAndMissingKeys)
{
  replaceLine("velocity", "(0 0 0); veloctiy (1 2 3)");
  expectError("did you mean 'velocity'?");
  SetUp();
  std::string text = readText(file());
  const std::regex line("\\n        projectedArea +[^;]*;");
  text = std::regex_replace(text, line, "", std::regex_constants::format_first_only);
  writeText(file(), text);
  expectError("projectedArea");
}

TEST_F(SolidsStateRejects, WrongTypes)
{
  replaceLine("position", "(0 zero 0)");
  expectError("(a number), found word 'zero'");
  SetUp();
  replaceLine("motion", "floating");
  expectError("expected one of 'free', 'fixed', 'prescribed'");
}

TEST_F(SolidsStateRejects, PrescribedTableOnlyOnPrescribedBodies)
{
  replaceLine("motion", "prescribed");
  expectError("a prescribed body needs its prescribedMotion table");
  SetUp();
  {
    std::string text = readText(file());
    const std::string at = "\n        contactMoment";
    text.insert(text.find(at), "\n        prescribedMotion { times (0); velocity ((0 0 0)); angularVelocity ((0 0 0)); }");
    writeText(file(), text);
  }
  expectError("only a prescribed body has a prescribedMotion table");
  SetUp();
  std::string text = readText(file());
  text = std::regex_replace(text, std::regex("times +\\(0 0\\.1 "), "times (0 0.5 ");
  writeText(file(), text);
  expectError("times must strictly increase", "lid");
}

TEST_F(SolidsStateRejects, PlanarMotionOnlyOnFreeBodiesWithAUnitNormal)
{
  replaceLine("planarMotion", "(0 0 2)");
  expectError("the planarMotion normal must be a unit vector");
  SetUp();
  replaceLine("motion", "fixed");
  expectError("only a free body has a planarMotion");
}

TEST(SolidsState, MissingFileOrNoBody)
{
  test::ScratchFolder scratch;
  EXPECT_THROW(readSolidsState(scratch.path() / "solids"), core::Error);
  writeText(scratch.path() / "solids", "bodies\n{\n}\n");
  EXPECT_THROW(readSolidsState(scratch.path() / "solids"), core::FatalIOError);
}

}  // namespace
}  // namespace gcsph::solids
