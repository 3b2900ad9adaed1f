// readTriangleMesh through assimp: a cube and an icosphere written by the test as ASCII
// STL, binary STL and OBJ read back with the mass properties, inside tests, distances and
// sampled areas they must have; and hostile files, each rejected with a message naming the
// file and, where there is one, the offending triangle.
#include "geometry/TriangleMeshReader.hpp"

#include "MeshFiles.hpp"
#include "ShapeChecks.hpp"

#include <numbers>
#include <random>

using namespace gcsph;
using namespace gcsph::geometry;
using namespace gcsph::geometry::test;

namespace {

// The message of the error reading `path`, after checking that it names the file.
std::string readError(const std::filesystem::path& path, double scale = 1.0)
{
  const std::string e = errorOf([&] { readTriangleMesh(path, scale); });
  EXPECT_NE(e.find(path.string()), std::string::npos) << "the message does not name the file: " << e;
  return e;
}

MeshData cubeWithoutTop()
{
  MeshData m = unitCube();
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);
  return m;
}

void expectUnitCube(const TriangleMesh& cube)
{
  const MassProperties m = cube.massProperties();
  EXPECT_NEAR(m.volume, 1.0, 1e-15);
  EXPECT_NEAR((m.centre - Eigen::Vector3d::Constant(0.5)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m.inertia - Eigen::Matrix3d::Identity() / 6.0).norm(), 0.0, 1e-15);
  EXPECT_EQ(cube.vertices().size(), 8u);
  // Inside and signed distance against the box formula.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    const Eigen::Vector3d q = (x - Eigen::Vector3d::Constant(0.5)).cwiseAbs() - Eigen::Vector3d::Constant(0.5);
    const double exact = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    if (std::abs(exact) < 1e-9) continue;
    EXPECT_EQ(cube.inside(x), exact < 0.0) << x.transpose();
    EXPECT_NEAR(cube.signedDistance(x), exact, 1e-12) << x.transpose();
  }
  const SurfaceSamples s = cube.sampleSurface(0.1);
  EXPECT_NEAR(s.totalArea(), 6.0, 1e-12);
  expectOnSurfaceAndOutward(cube, s, 0.1, 1e-12);
}

}  // namespace

TEST(TriangleMeshReader, ReadsACubeFromAsciiStl)
{
  const TemporaryFolder dir;
  writeAsciiStl(dir / "cube.stl", unitCube());
  const TriangleMesh cube = readTriangleMesh(dir / "cube.stl");
  EXPECT_EQ(cube.source(), (dir / "cube.stl").string());
  EXPECT_EQ(cube.triangleCount(), 12);
  expectUnitCube(cube);
}

TEST(TriangleMeshReader, ReadsACubeFromBinaryStlAndObj)
{
  const TemporaryFolder dir;
  writeBinaryStl(dir / "cube.stl", unitCube());
  expectUnitCube(readTriangleMesh(dir / "cube.stl"));
  writeObj(dir / "cube.obj", unitCube());
  expectUnitCube(readTriangleMesh(dir / "cube.obj"));
}

TEST(TriangleMeshReader, SplitsTheQuadrilateralsOfAnObjAndSaysSo)
{
  const TemporaryFolder dir;
  const MeshData c = unitCube();
  writeObj(dir / "quads.obj", c.vertices,
           {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}});
  const TriangleMesh cube = readTriangleMesh(dir / "quads.obj");
  EXPECT_EQ(cube.triangleCount(), 12);
  ASSERT_FALSE(cube.notes().empty());
  EXPECT_NE(cube.notes()[0].find("split 6 planar convex polygons"), std::string::npos) << cube.notes()[0];
  expectUnitCube(cube);
}

TEST(TriangleMeshReader, IcosphereFromEveryFormatHasTheVolumeOfItsPolyhedron)
{
  const TemporaryFolder dir;
  const double r = 0.02;  // 2 cm, written in millimetres and read with scale 0.001
  const MeshData mm = icosphere(3, 1000.0 * r, {5.0, -3.0, 12.0});
  const MeshData ref = roundedToFloat(mm);  // what assimp holds
  MeshData refMetres = ref;
  for (auto& v : refMetres.vertices) v *= 1e-3;
  const double volume = coneVolume(refMetres);
  // The text files get the float-rounded coordinates too (9 digits hold a float exactly).
  writeAsciiStl(dir / "ball.stl", ref);
  writeBinaryStl(dir / "ballBinary.stl", mm);
  writeObj(dir / "ball.obj", ref);
  for (const char* name : {"ball.stl", "ballBinary.stl", "ball.obj"}) {
    const TriangleMesh ball = readTriangleMesh(dir / name, 1e-3);
    EXPECT_EQ(ball.triangleCount(), 1280) << name;
    EXPECT_EQ(ball.vertices().size(), 642u) << name;
    const MassProperties m = ball.massProperties();
    EXPECT_NEAR(m.volume, volume, 1e-12 * volume) << name;
    EXPECT_NEAR((m.centre - Eigen::Vector3d(5e-3, -3e-3, 12e-3)).norm(), 0.0, 1e-9) << name;
    const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    EXPECT_NEAR(m.volume, exact, 0.01 * exact) << name;
    const SurfaceSamples s = ball.sampleSurface(2e-3);
    EXPECT_NEAR(s.totalArea(), ball.surfaceArea(), 1e-12 * ball.surfaceArea()) << name;
    EXPECT_NEAR(ball.surfaceArea(), 4.0 * std::numbers::pi * r * r, 0.01 * 4.0 * std::numbers::pi * r * r) << name;
    EXPECT_TRUE(ball.inside({5e-3, -3e-3, 12e-3}));
    EXPECT_FALSE(ball.inside({5e-3 + 1.01 * r, -3e-3, 12e-3}));
  }
}

// ----- hostile input -----

TEST(TriangleMeshReader, RejectsAMissingFileABadScaleAndOtherFormats)
{
  const TemporaryFolder dir;
  EXPECT_NE(readError(dir / "nothing.stl").find("no such file"), std::string::npos);
  writeAsciiStl(dir / "cube.stl", unitCube());
  EXPECT_NE(readError(dir / "cube.stl", 0.0).find("scale 0 must be positive"), std::string::npos);
  EXPECT_NE(readError(dir / "cube.stl", -1e-3).find("must be positive"), std::string::npos);
  std::ofstream(dir / "cube.ply") << "ply\n";
  EXPECT_NE(readError(dir / "cube.ply").find("STL (.stl) and OBJ (.obj)"), std::string::npos);
}

TEST(TriangleMeshReader, RejectsAnEmptyFile)
{
  const TemporaryFolder dir;
  std::ofstream(dir / "empty.stl").close();
  EXPECT_NE(readError(dir / "empty.stl").find("is empty"), std::string::npos);
  std::ofstream(dir / "empty.obj") << "# nothing here\n";
  const std::string e = readError(dir / "empty.obj");
  EXPECT_TRUE(e.find("no meshes") != std::string::npos || e.find("cannot be read") != std::string::npos) << e;
}

TEST(TriangleMeshReader, RejectsFilesAssimpCannotParse)
{
  const TemporaryFolder dir;
  std::ofstream(dir / "garbage.stl") << "solid garbage\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0\n";
  readError(dir / "garbage.stl");  // names the file, whatever assimp makes of it
  std::ofstream(dir / "garbage.obj") << "f 1 2 3\n";  // a face of vertices that do not exist
  readError(dir / "garbage.obj");
}

TEST(TriangleMeshReader, RejectsATruncatedBinaryStlNamingTheTriangle)
{
  const TemporaryFolder dir;
  writeBinaryStl(dir / "cut.stl", unitCube());
  std::filesystem::resize_file(dir / "cut.stl", 84 + 50 * 7 + 20);
  const std::string e = readError(dir / "cut.stl");
  EXPECT_NE(e.find("truncated binary STL"), std::string::npos) << e;
  EXPECT_NE(e.find("12 triangles"), std::string::npos) << e;
  EXPECT_NE(e.find("stop in triangle 7"), std::string::npos) << e;
  std::filesystem::resize_file(dir / "cut.stl", 40);
  EXPECT_NE(readError(dir / "cut.stl").find("too short for a binary STL"), std::string::npos);
}

TEST(TriangleMeshReader, RejectsAnOpenMeshNamingTheTriangle)
{
  const TemporaryFolder dir;
  writeAsciiStl(dir / "open.stl", cubeWithoutTop());
  const std::string e = readError(dir / "open.stl");
  EXPECT_NE(e.find("not closed"), std::string::npos) << e;
  EXPECT_NE(e.find("of triangle 3 [(0 0 0) (1 0 1) (0 0 1)]"), std::string::npos) << e;
}

TEST(TriangleMeshReader, RejectsAFlippedMeshSayingToFlipIt)
{
  const TemporaryFolder dir;
  MeshData m = unitCube();
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  writeBinaryStl(dir / "flipped.stl", m);
  const std::string e = readError(dir / "flipped.stl");
  EXPECT_NE(e.find("oriented inward"), std::string::npos) << e;
  EXPECT_NE(e.find("flip it"), std::string::npos) << e;
  EXPECT_NE(e.find("triangle 0 [(0 0 0) (1 1 0) (0 1 0)]"), std::string::npos) << e;
}

TEST(TriangleMeshReader, RejectsOneReversedTriangleNamingIt)
{
  const TemporaryFolder dir;
  MeshData m = icosphere(1);
  std::swap(m.triangles[17][1], m.triangles[17][2]);
  writeObj(dir / "reversed.obj", m);
  writeAsciiStl(dir / "reversed.stl", m);
  for (const char* name : {"reversed.obj", "reversed.stl"}) {
    const std::string e = readError(dir / name);
    EXPECT_NE(e.find("inconsistent"), std::string::npos) << e;
    EXPECT_NE(e.find("triangle 17 looks reversed"), std::string::npos) << e;
  }
}

TEST(TriangleMeshReader, RejectsANanVertexNamingTheTriangle)
{
  const TemporaryFolder dir;
  MeshData m = unitCube();
  m.vertices[6].y() = std::numeric_limits<double>::quiet_NaN();
  writeBinaryStl(dir / "nan.stl", m);
  const std::string e = readError(dir / "nan.stl");
  EXPECT_NE(e.find("not a finite number"), std::string::npos) << e;
  // assimp's vertex joining turns the whole vertex into NaN; the triangle is what counts.
  EXPECT_NE(e.find("triangle 2 [(0 0 1) (1 0 1) ("), std::string::npos) << e;
  EXPECT_NE(e.find("nan"), std::string::npos) << e;
}

TEST(TriangleMeshReader, RejectsADegenerateTriangleNamingIt)
{
  const TemporaryFolder dir;
  MeshData m = unitCube();
  m.vertices.push_back({0.5, 0.5, 1.0});
  m.triangles.insert(m.triangles.begin() + 4, Triangle{4, 8, 6});
  writeAsciiStl(dir / "degenerate.stl", m);
  const std::string e = readError(dir / "degenerate.stl");
  EXPECT_NE(e.find("triangle 4 [(0 0 1) (0.5 0.5 1) (1 1 1)] is degenerate"), std::string::npos) << e;
}

TEST(TriangleMeshReader, RejectsNonPlanarPolygonsAndLines)
{
  const TemporaryFolder dir;
  MeshData c = unitCube();
  c.vertices[6].z() = 1.2;  // the top quad 4 5 6 7 is no longer planar
  writeObj(dir / "bent.obj", c.vertices,
           {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}});
  const std::string e = readError(dir / "bent.obj");
  EXPECT_NE(e.find("not a planar convex polygon"), std::string::npos) << e;
  EXPECT_NE(e.find("face 1 "), std::string::npos) << e;
  EXPECT_NE(e.find("(1 1 1.2"), std::string::npos) << e;
  writeObj(dir / "lines.obj", unitCube());
  std::ofstream(dir / "lines.obj", std::ios::app) << "l 1 2\n";
  EXPECT_NE(readError(dir / "lines.obj").find("line"), std::string::npos);
}
