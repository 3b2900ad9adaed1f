#include "particles/CloudIO.hpp"

#include "ParticleFill.hpp"
#include "common/Backends.hpp"
#include "core/Error.hpp"
#include "core/FieldIO.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>
#include <vector>

namespace gcsph::particles {
namespace {

namespace fs = std::filesystem;
using core::WriteFormat;
using parallel::Backend;

// A fresh folder per test, removed afterwards.
class ScratchCase {
public:
  ScratchCase()
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    root_ = fs::temp_directory_path() / ("gcsph-cloudio-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  ~ScratchCase() { fs::remove_all(root_); }
  const fs::path& root() const { return root_; }

private:
  fs::path root_;
};

template <class Real>
void roundTrip(const fs::path& timeDir, CloudLayout layout, WriteFormat format, Backend space, Index n)
{
  const std::string cloud = layout == CloudLayout::fluid ? "fluid" : "boundary";
  const ParticleStore<Real> written(test::filledHostStore<Real>(n), space);
  writeCloud(timeDir, cloud, written, layout, format);

  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(cloudPath(timeDir, cloud))) files.push_back(e.path().filename());
  std::sort(files.begin(), files.end());
  auto expectedFiles = cloudFieldNames(layout);
  // filledHostStore has solidSurface particles (kind 3) from n = 4 on: their boundary
  // cloud carries the body frame.
  if (layout == CloudLayout::boundary && n > 3)
    for (const auto& f : bodyFrameFieldNames()) expectedFiles.push_back(f);
  std::sort(expectedFiles.begin(), expectedFiles.end());
  EXPECT_EQ(files, expectedFiles);

  const auto read = readCloud<Real>(timeDir, cloud, layout, space);
  EXPECT_EQ(read.space(), space);
  ASSERT_EQ(read.size(), n);
  const ParticleStore<Real> host(read, Backend::cpu);
  EXPECT_EQ(host.hasBodyFrame(), layout == CloudLayout::boundary && n > 3);
  if (layout == CloudLayout::boundary) {
    for (Index i = 0; i < n; ++i) test::expectParticle(host, i, i);
  } else {
    // A fluid cloud has no boundary fields: they read as "none".
    const auto v = host.cview();
    const auto w = test::filledHostStore<Real>(n);
    for (Index i = 0; i < n; ++i) {
      EXPECT_EQ(v.position[i], w.cview().position[i]);
      EXPECT_EQ(v.velocity[i], w.cview().velocity[i]);
      EXPECT_EQ(v.rho[i], w.cview().rho[i]);
      EXPECT_EQ(v.p[i], w.cview().p[i]);
      EXPECT_EQ(v.mass[i], w.cview().mass[i]);
      EXPECT_EQ(v.kind[i], w.cview().kind[i]);
      EXPECT_EQ(v.normal[i], (Vec3<Real>{}));
      EXPECT_EQ(v.area[i], Real(0));
      EXPECT_EQ(v.bodyId[i], -1);
    }
  }
}

using RoundTripParam = std::tuple<Backend, WriteFormat, CloudLayout>;

class CloudRoundTrip : public ::testing::TestWithParam<RoundTripParam> {};

TEST_P(CloudRoundTrip, FloatAndDouble)
{
  const auto [space, format, layout] = GetParam();
  GCSPH_SKIP_IF_UNAVAILABLE(space);
  ScratchCase scratch;
  roundTrip<double>(scratch.root() / "0.5", layout, format, space, 257);
  roundTrip<float>(scratch.root() / "1", layout, format, space, 257);
  roundTrip<double>(scratch.root() / "2", layout, format, space, 0);  // an empty cloud
}

std::string roundTripName(const ::testing::TestParamInfo<RoundTripParam>& info)
{
  const auto [space, format, layout] = info.param;
  return std::string(parallel::backendName(space)) + "_" + std::string(core::writeFormatName(format)) + "_" +
         (layout == CloudLayout::fluid ? "fluid" : "boundary");
}

INSTANTIATE_TEST_SUITE_P(All, CloudRoundTrip,
                         ::testing::Combine(::testing::ValuesIn(test::allBackends()),
                                            ::testing::Values(WriteFormat::ascii, WriteFormat::binary),
                                            ::testing::Values(CloudLayout::fluid, CloudLayout::boundary)),
                         roundTripName);

TEST(CloudIO, HeadersNameFieldAndLocation)
{
  ScratchCase scratch;
  writeCloud(scratch.root() / "0.25", "fluid", test::filledHostStore<double>(3), CloudLayout::fluid,
             WriteFormat::binary);
  const auto h = core::readFieldHeader(cloudPath(scratch.root() / "0.25", "fluid") / "U");
  EXPECT_EQ(h.className, "vectorField");
  EXPECT_EQ(h.object, "U");
  EXPECT_EQ(h.location, "0.25/lagrangian/fluid");
  EXPECT_EQ(h.format, WriteFormat::binary);
  EXPECT_EQ(core::readFieldHeader(cloudPath(scratch.root() / "0.25", "fluid") / "kind").className, "labelField");
  EXPECT_EQ(core::readFieldHeader(cloudPath(scratch.root() / "0.25", "fluid") / "p").className, "scalarField");

  // A temporary folder written for time 3: the header names the time, not the folder.
  writeCloud(scratch.root() / ".3.tmp-1", "boundary", test::filledHostStore<double>(3), CloudLayout::boundary,
             WriteFormat::ascii, "3");
  EXPECT_EQ(core::readFieldHeader(cloudPath(scratch.root() / ".3.tmp-1", "boundary") / "dS").location,
            "3/lagrangian/boundary");
}

TEST(CloudIO, DoubleFilesReadIntoFloatStoresConvert)
{
  ScratchCase scratch;
  ParticleStore<double> s = test::filledHostStore<double>(2);
  s.view().p[1] = 0.1;  // not a float: read back rounded to the nearest float
  s.view().position[0] = Vec3<double>{1.0 / 3.0, -2e-7, 123456.789};
  writeCloud(scratch.root() / "0", "fluid", s, CloudLayout::fluid, WriteFormat::ascii);
  const auto f = readCloud<float>(scratch.root() / "0", "fluid", CloudLayout::fluid);
  EXPECT_EQ(f.cview().p[1], 0.1f);
  EXPECT_EQ(f.cview().position[0], (Vec3<float>{1.0f / 3.0f, -2e-7f, 123456.789f}));
  EXPECT_EQ(f.cview().rho[0], 1000.0f);
}

TEST(CloudIO, ValuesBeyondFloatAreAnErrorForFloatStores)
{
  ScratchCase scratch;
  ParticleStore<double> s = test::filledHostStore<double>(4);
  s.view().p[2] = 1e300;
  writeCloud(scratch.root() / "0", "fluid", s, CloudLayout::fluid, WriteFormat::binary);
  EXPECT_NO_THROW(readCloud<double>(scratch.root() / "0", "fluid", CloudLayout::fluid));
  try {
    readCloud<float>(scratch.root() / "0", "fluid", CloudLayout::fluid);
    FAIL() << "expected a FatalIOError";
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().file, (cloudPath(scratch.root() / "0", "fluid") / "p").string());
    EXPECT_NE(std::string(e.what()).find("entry 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("overflows single precision"), std::string::npos) << e.what();
  }
}

TEST(CloudIO, MissingFieldFileIsNamed)
{
  ScratchCase scratch;
  const fs::path t = scratch.root() / "0";
  writeCloud(t, "boundary", test::filledHostStore<double>(5), CloudLayout::boundary, WriteFormat::ascii);
  fs::remove(cloudPath(t, "boundary") / "dS");
  try {
    readCloud<double>(t, "boundary", CloudLayout::boundary);
    FAIL() << "expected an Error";
  } catch (const core::Error& e) {
    EXPECT_EQ(std::string(e.what()), "missing field file " + (cloudPath(t, "boundary") / "dS").string() +
                                         " of the boundary cloud 'boundary' (a boundary cloud has the fields "
                                         "positions, U, p, rho, mass, kind, n, dS, bodyId)");
  }
  // Without the boundary fields, the same files still read as a fluid layout.
  EXPECT_EQ(readCloud<double>(t, "boundary", CloudLayout::fluid).size(), 5);

  // A fluid cloud read as a boundary cloud lacks n.
  writeCloud(t, "fluid", test::filledHostStore<double>(5), CloudLayout::fluid, WriteFormat::ascii);
  try {
    readCloud<double>(t, "fluid", CloudLayout::boundary);
    FAIL() << "expected an Error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find((cloudPath(t, "fluid") / "n").string()), std::string::npos) << e.what();
  }
  // No cloud at all.
  EXPECT_THROW(readCloud<float>(scratch.root() / "7", "fluid", CloudLayout::fluid), core::Error);
}

TEST(CloudIO, LengthMismatchNamesTheFile)
{
  ScratchCase scratch;
  const fs::path t = scratch.root() / "0";
  writeCloud(t, "boundary", test::filledHostStore<double>(5), CloudLayout::boundary, WriteFormat::binary);
  const fs::path u = cloudPath(t, "boundary") / "U";
  core::writeVectorField(u, std::vector<core::Vector>(4, core::Vector{0, 0, 0}), WriteFormat::binary);
  try {
    readCloud<double>(t, "boundary", CloudLayout::boundary);
    FAIL() << "expected a FatalIOError";
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().file, u.string());
    EXPECT_EQ(e.message(), "4 entries, but " + (cloudPath(t, "boundary") / "positions").string() +
                               " has 5 particles: every field of a cloud needs one entry per particle");
  }
  // A longer label field is caught the same way.
  core::writeVectorField(u, std::vector<core::Vector>(5, core::Vector{0, 0, 0}), WriteFormat::ascii);
  const fs::path body = cloudPath(t, "boundary") / "bodyId";
  core::writeLabelField(body, std::vector<std::int32_t>(6, 0), WriteFormat::ascii);
  try {
    readCloud<float>(t, "boundary", CloudLayout::boundary);
    FAIL() << "expected a FatalIOError";
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().file, body.string());
  }
}

TEST(CloudIO, InvalidKindAndBodyId)
{
  ScratchCase scratch;
  const fs::path t = scratch.root() / "0";
  writeCloud(t, "boundary", test::filledHostStore<double>(3), CloudLayout::boundary, WriteFormat::ascii);
  const fs::path kind = cloudPath(t, "boundary") / "kind";
  core::writeLabelField(kind, std::vector<std::int32_t>{0, 4, 1}, WriteFormat::ascii);
  try {
    readCloud<double>(t, "boundary", CloudLayout::boundary);
    FAIL() << "expected a FatalIOError";
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().file, kind.string());
    EXPECT_EQ(e.message(), "entry 1 = 4 is not a particle kind (0 fluid, 1 wall, 2 symmetry, 3 solidSurface)");
  }
  core::writeLabelField(kind, std::vector<std::int32_t>{0, 1, 3}, WriteFormat::ascii);
  const fs::path body = cloudPath(t, "boundary") / "bodyId";
  core::writeLabelField(body, std::vector<std::int32_t>{-1, -2, 0}, WriteFormat::binary);
  try {
    readCloud<double>(t, "boundary", CloudLayout::boundary);
    FAIL() << "expected a FatalIOError";
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().file, body.string());
    EXPECT_EQ(e.message(), "entry 1 = -2 is not a body index (-1 for none, else 0, 1, ...)");
  }
}

TEST(CloudIO, FluidAndBoundaryReadIntoOneStoreFluidFirst)
{
  ScratchCase scratch;
  const fs::path t = scratch.root() / "0";
  // Fluid particles of kind 0 only, boundary particles of kinds 1..3 only.
  auto fluid = test::filledHostStore<double>(8);
  for (Index i = 0; i < fluid.size(); ++i) fluid.view().kind[i] = ParticleKind::fluid;
  auto boundary = test::filledHostStore<double>(5);
  for (Index i = 0; i < boundary.size(); ++i) boundary.view().kind[i] = ParticleKind::wall;
  writeCloud(t, "fluid", fluid, CloudLayout::fluid, WriteFormat::binary);
  writeCloud(t, "boundary", boundary, CloudLayout::boundary, WriteFormat::binary);
  const auto all = readFluidAndBoundary<double>(t);
  ASSERT_EQ(all.size(), 13);
  const auto v = all.cview();
  for (Index i = 0; i < 8; ++i) {
    EXPECT_EQ(v.position[i], fluid.cview().position[i]);
    EXPECT_EQ(v.kind[i], ParticleKind::fluid);
    EXPECT_EQ(v.bodyId[i], -1);  // a fluid cloud has no bodyId field
  }
  for (Index i = 0; i < 5; ++i) {
    EXPECT_EQ(v.position[8 + i], boundary.cview().position[i]);
    EXPECT_EQ(v.normal[8 + i], boundary.cview().normal[i]);
    EXPECT_EQ(v.kind[8 + i], ParticleKind::wall);
  }
  // A boundary particle of kind fluid is named.
  boundary.view().kind[3] = ParticleKind::fluid;
  writeCloud(t, "boundary", boundary, CloudLayout::boundary, WriteFormat::binary);
  try {
    readFluidAndBoundary<double>(t);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(std::string(e.what()), cloudPath(t, "boundary").string() + ": particle 3 is of kind fluid (0)");
  }
}

TEST(CloudIO, BodyFrameFilesOnlyWithSolidSurfaceParticles)
{
  ScratchCase scratch;
  // Walls only: no body-frame files, with or without a body frame in the store, and the
  // files are byte for byte those of a store that never had one (fluid-only cases).
  auto walls = test::filledHostStore<double>(6);
  for (Index i = 0; i < walls.size(); ++i) walls.view().kind[i] = ParticleKind::wall;
  ParticleStore<double> plain(walls, Backend::cpu);
  plain.setBodyFrame(false);
  writeCloud(scratch.root() / "1", "boundary", walls, CloudLayout::boundary, WriteFormat::ascii, "1");
  writeCloud(scratch.root() / "2", "boundary", plain, CloudLayout::boundary, WriteFormat::ascii, "1");
  for (const auto& f : cloudFieldNames(CloudLayout::boundary)) {
    const auto read = [&](const char* t) {
      std::ifstream in(cloudPath(scratch.root() / t, "boundary") / f, std::ios::binary);
      return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(read("1"), read("2")) << f;
  }
  for (const auto& f : bodyFrameFieldNames()) {
    EXPECT_FALSE(fs::exists(cloudPath(scratch.root() / "1", "boundary") / f)) << f;
    EXPECT_FALSE(fs::exists(cloudPath(scratch.root() / "2", "boundary") / f)) << f;
  }
  EXPECT_FALSE(readCloud<double>(scratch.root() / "1", "boundary", CloudLayout::boundary).hasBodyFrame());

  // A fluid cloud never gets them, whatever its kinds.
  writeCloud(scratch.root() / "3", "fluid", test::filledHostStore<double>(6), CloudLayout::fluid, WriteFormat::ascii);
  EXPECT_FALSE(fs::exists(cloudPath(scratch.root() / "3", "fluid") / "bodyPosition"));
}

TEST(CloudIO, SolidSurfaceParticlesNeedTheBodyFrame)
{
  ScratchCase scratch;
  const fs::path t = scratch.root() / "0";
  ParticleStore<double> s = test::filledHostStore<double>(5);  // particle 3 is a solidSurface particle
  ParticleStore<double> noFrame(s, Backend::cpu);
  noFrame.setBodyFrame(false);
  try {
    writeCloud(t, "boundary", noFrame, CloudLayout::boundary, WriteFormat::ascii);
    FAIL() << "expected an Error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("has solidSurface particles but no body-frame fields"), std::string::npos)
        << e.what();
  }

  writeCloud(t, "boundary", s, CloudLayout::boundary, WriteFormat::binary);
  fs::remove(cloudPath(t, "boundary") / "bodyNormal");
  try {
    readCloud<double>(t, "boundary", CloudLayout::boundary);
    FAIL() << "expected an Error";
  } catch (const core::Error& e) {
    EXPECT_EQ(std::string(e.what()), "missing field file " + (cloudPath(t, "boundary") / "bodyNormal").string() +
                                         ": a boundary cloud's body-frame fields bodyPosition and bodyNormal come "
                                         "together");
  }
  fs::remove(cloudPath(t, "boundary") / "bodyPosition");
  try {
    readCloud<double>(t, "boundary", CloudLayout::boundary);
    FAIL() << "expected a FatalIOError";
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().file, (cloudPath(t, "boundary") / "kind").string());
    EXPECT_EQ(e.message(), "particle 3 is a solidSurface particle, but the cloud has no bodyPosition and bodyNormal "
                           "files (gcsphMeshSolids writes them)");
  }

  // A wrong length is named like any other field's.
  writeCloud(t, "boundary", s, CloudLayout::boundary, WriteFormat::ascii);
  const fs::path x = cloudPath(t, "boundary") / "bodyPosition";
  core::writeVectorField(x, std::vector<core::Vector>(4, core::Vector{0, 0, 0}), WriteFormat::ascii);
  try {
    readCloud<double>(t, "boundary", CloudLayout::boundary);
    FAIL() << "expected a FatalIOError";
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().file, x.string());
  }
}

TEST(CloudIO, FluidAndBoundaryKeepTheBodyFrame)
{
  ScratchCase scratch;
  const fs::path t = scratch.root() / "0";
  auto fluid = test::filledHostStore<double>(3);
  for (Index i = 0; i < fluid.size(); ++i) fluid.view().kind[i] = ParticleKind::fluid;
  auto boundary = test::filledHostStore<double>(4);
  for (Index i = 0; i < boundary.size(); ++i) boundary.view().kind[i] = ParticleKind::solidSurface;
  writeCloud(t, "fluid", fluid, CloudLayout::fluid, WriteFormat::ascii);
  writeCloud(t, "boundary", boundary, CloudLayout::boundary, WriteFormat::ascii);
  const auto all = readFluidAndBoundary<double>(t);
  ASSERT_TRUE(all.hasBodyFrame());
  const auto v = all.cview();
  for (Index i = 0; i < 3; ++i) {
    EXPECT_EQ(v.bodyPosition[i], (Vec3<double>{}));
    EXPECT_EQ(v.bodyNormal[i], (Vec3<double>{}));
  }
  for (Index i = 0; i < 4; ++i) {
    EXPECT_EQ(v.bodyPosition[3 + i], boundary.cview().bodyPosition[i]);
    EXPECT_EQ(v.bodyNormal[3 + i], boundary.cview().bodyNormal[i]);
  }
}

}  // namespace
}  // namespace gcsph::particles
