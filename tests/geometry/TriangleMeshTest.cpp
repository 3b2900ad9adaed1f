// TriangleMesh built from arrays: mass properties against closed forms (the cube exactly,
// the icosphere against an independent cone sum and converging to 4/3 pi r^3), inside
// tests and signed distances against the box formula and the voxel cells, projected
// areas (convex exactly, non-convex against casting lines), sampling (areas add up,
// particles on the surface, outward, spaced; small triangles gathered), and every check
// of construction with the triangle it names.
#include "geometry/TriangleMesh.hpp"

#include "MeshBuilders.hpp"
#include "ShapeChecks.hpp"

#include <numbers>
#include <random>

using namespace gcsph;
using namespace gcsph::geometry;
using namespace gcsph::geometry::test;

namespace {

TriangleMesh build(const MeshData& m, const std::string& name = "test mesh")
{
  return TriangleMesh(m.vertices, m.triangles, name);
}

// The mesh with every triangle written separately (three vertices of its own), as STL
// stores it.
MeshData unshared(const MeshData& m)
{
  MeshData s;
  for (const auto& t : m.triangles) {
    const int b = static_cast<int>(s.vertices.size());
    for (int v : t) s.vertices.push_back(m.vertices[v]);
    s.triangles.push_back({b, b + 1, b + 2});
  }
  return s;
}

double boxSdf(const Eigen::Vector3d& x, const Eigen::Vector3d& centre, const Eigen::Vector3d& h)
{
  const Eigen::Vector3d q = (x - centre).cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// A U of five voxels in the plane z = 0, open towards +y: non-convex in x and y.
std::set<std::array<int, 3>> uCells()
{
  return {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 1, 0}};
}

}  // namespace

TEST(TriangleMesh, CubeMassPropertiesAreExact)
{
  const TriangleMesh cube = build(unitCube());
  const MassProperties m = cube.massProperties();
  EXPECT_NEAR(m.volume, 1.0, 1e-15);
  EXPECT_NEAR((m.centre - Eigen::Vector3d::Constant(0.5)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m.inertia - Eigen::Matrix3d::Identity() / 6.0).norm(), 0.0, 1e-15);
  EXPECT_NEAR(cube.surfaceArea(), 6.0, 1e-15);
  EXPECT_EQ(cube.boundingBox().min, Eigen::Vector3d::Zero());
  EXPECT_EQ(cube.boundingBox().max, Eigen::Vector3d::Ones());
}

TEST(TriangleMesh, WeldsTheSeparateTrianglesOfAnStlLikeInput)
{
  const TriangleMesh cube = build(unshared(unitCube()));
  EXPECT_EQ(cube.vertices().size(), 8u);
  ASSERT_EQ(cube.notes().size(), 1u);
  EXPECT_NE(cube.notes()[0].find("joined 28 duplicate vertices"), std::string::npos) << cube.notes()[0];
  EXPECT_NEAR(cube.massProperties().volume, 1.0, 1e-15);
  // Near-duplicates within the tolerance join too.
  MeshData noisy = unshared(unitCube());
  for (std::size_t v = 0; v < noisy.vertices.size(); ++v) noisy.vertices[v].x() += (v % 3) * 1e-9;
  EXPECT_EQ(build(noisy).vertices().size(), 8u);
}

TEST(TriangleMesh, IcosphereVolumeMatchesTheConeSumAndConvergesToTheBall)
{
  const double r = 0.7;
  const Eigen::Vector3d c(0.2, -0.1, 0.4);
  double previousError = 1.0;
  for (int level = 0; level <= 4; ++level) {
    const MeshData data = icosphere(level, r, c);
    const TriangleMesh mesh = build(data);
    const MassProperties m = mesh.massProperties();
    // The cone sum is about the origin, the mesh is not there: translation-invariant.
    const double v = coneVolume(data);
    EXPECT_NEAR(m.volume, v, 1e-13 * v) << "level " << level;
    EXPECT_NEAR((m.centre - c).norm(), 0.0, 1e-13) << "level " << level;
    const double ball = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double error = (ball - m.volume) / ball;
    EXPECT_GT(error, 0.0);  // inscribed
    if (level > 0) {
      EXPECT_LT(error, 0.35 * previousError) << "level " << level;  // second order: about 1/4 per level
    }
    previousError = error;
    const Eigen::Matrix3d ballInertia = 0.4 * ball * r * r * Eigen::Matrix3d::Identity();
    EXPECT_NEAR((m.inertia - ballInertia).norm() / ballInertia.norm(), 0.0, 3.0 * error) << "level " << level;
  }
  EXPECT_LT(previousError, 2.5e-3);
}

TEST(TriangleMesh, InsideAndSignedDistanceMatchTheBoxFormula)
{
  // The unit cube stretched, rotated and moved.
  const Eigen::Vector3d h(0.5, 0.2, 0.35), t(0.3, -1.0, 2.0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  MeshData data = unitCube();
  for (auto& x : data.vertices) x = R * (2.0 * h.cwiseProduct(x - Eigen::Vector3d::Constant(0.5))) + t;
  const TriangleMesh box = build(data);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int in = 0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector3d x = t + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double exact = boxSdf(R.transpose() * (x - t), Eigen::Vector3d::Zero(), h);
    if (std::abs(exact) < 1e-9) continue;
    EXPECT_EQ(box.inside(x), exact < 0.0) << x.transpose();
    in += exact < 0.0;
    const SurfacePoint sp = box.closestSurfacePoint(x);
    EXPECT_NEAR(sp.signedDistance, exact, 1e-12) << x.transpose();
    EXPECT_NEAR(box.signedDistance(x), exact, 1e-12);
    EXPECT_NEAR((x - sp.point).norm(), std::abs(exact), 1e-12);
    EXPECT_NEAR(sp.normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(box.windingNumber(x), exact < 0.0 ? 1.0 : 0.0, 1e-9);
  }
  EXPECT_GT(in, 100);
}

TEST(TriangleMesh, InsideIsRobustAtEdgesAndVertices)
{
  // Points just inside and outside the cube, next to its edges and corners, where a ray
  // would graze the seams between triangles.
  const TriangleMesh cube = build(unitCube());
  const double e = 1e-7;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(0, 0, 0.5),
                                   Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0.5, 0.5, 0)}) {
    // Towards the centre is inside, away from it outside.
    const Eigen::Vector3d dir = (Eigen::Vector3d::Constant(0.5) - p).normalized();
    if (dir.allFinite() && (p - Eigen::Vector3d::Constant(0.5)).norm() > 0.1) {
      EXPECT_TRUE(cube.inside(p + e * dir)) << p.transpose();
      EXPECT_FALSE(cube.inside(p - e * dir)) << p.transpose();
    }
  }
  // On the diagonal of a face (the seam between its two triangles).
  EXPECT_TRUE(cube.inside({0.3, 0.3, e}));
  EXPECT_FALSE(cube.inside({0.3, 0.3, -e}));
}

TEST(TriangleMesh, VoxelUInsideAndMassProperties)
{
  const auto cells = uCells();
  const TriangleMesh u = build(voxelSurface(cells), "U");
  const MassProperties m = u.massProperties();
  EXPECT_NEAR(m.volume, 5.0, 1e-13);
  // Centre: the mean of the cell centres.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& k : cells) c += Eigen::Vector3d(k[0] + 0.5, k[1] + 0.5, k[2] + 0.5) / 5.0;
  EXPECT_NEAR((m.centre - c).norm(), 0.0, 1e-13);
  // Inertia: each cube's own (1/6) plus the parallel-axis term.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const auto& k : cells) {
    const Eigen::Vector3d d = Eigen::Vector3d(k[0] + 0.5, k[1] + 0.5, k[2] + 0.5) - c;
    inertia += Eigen::Matrix3d::Identity() / 6.0 + (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  EXPECT_NEAR((m.inertia - inertia).norm(), 0.0, 1e-12);
  EXPECT_NEAR(u.surfaceArea(), 22.0, 1e-13);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-0.5, 3.5), z(-0.5, 1.5);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d p(x(rng), x(rng), z(rng));
    const std::array<int, 3> cell{static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())),
                                  static_cast<int>(std::floor(p.z()))};
    EXPECT_EQ(u.inside(p), cells.count(cell) == 1) << p.transpose();
  }
}

TEST(TriangleMesh, ProjectedAreaOfConvexMeshes)
{
  const TriangleMesh cube = build(unitCube());
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-1, 0.2, 0.5)})
    EXPECT_NEAR(cube.projectedArea(d), d.normalized().cwiseAbs().sum(), 1e-12) << d.transpose();
  const MeshData data = icosphere(3, 0.5);
  const TriangleMesh ball = build(data);
  const Eigen::Vector3d d = Eigen::Vector3d(0.3, -0.4, 0.8).normalized();
  double convex = 0.0;  // 1/2 sum |n.d| A, exact for a convex mesh
  for (int t = 0; t < ball.triangleCount(); ++t) convex += 0.5 * std::abs(ball.triangleNormal(t).dot(d)) * ball.triangleArea(t);
  EXPECT_NEAR(ball.projectedArea(d), convex, 1e-10 * convex);
  EXPECT_NE(errorOf([&] { ball.projectedArea(Eigen::Vector3d::Zero()); }).find("non-zero"), std::string::npos);
}

TEST(TriangleMesh, ProjectedAreaOfANonConvexMeshIsTheUnionOfTheShadows)
{
  const MeshData data = voxelSurface(uCells());
  const TriangleMesh u = build(data, "U");
  // Along the axes the shadow is a count of voxel columns; along x the two arms overlap
  // (the front-facing areas add up to 3, the shadow is 2).
  EXPECT_NEAR(u.projectedArea({1, 0, 0}), 2.0, 1e-12);
  EXPECT_NEAR(u.projectedArea({0, -1, 0}), 3.0, 1e-12);
  EXPECT_NEAR(u.projectedArea({0, 0, 1}), 5.0, 1e-12);
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, 0.3, 0.1), Eigen::Vector3d(0.2, 1, 0.5)}) {
    const Eigen::Vector3d n = d.normalized();
    const double raster = rasterMeshShadow(data, n, 300);
    EXPECT_NEAR(u.projectedArea(n), raster, 0.01 * raster) << n.transpose();
  }
}

TEST(TriangleMesh, SampledAreasAddUpAndParticlesLieOnTheSurface)
{
  const TriangleMesh cube = build(unitCube());
  for (double delta0 : {0.5, 0.1, 0.04}) {
    const SurfaceSamples s = cube.sampleSurface(delta0);
    EXPECT_NEAR(s.totalArea(), 6.0, 1e-12) << delta0;
    expectOnSurfaceAndOutward(cube, s, delta0, 1e-12);
    // About one particle per delta0^2 once the triangles hold several.
    if (delta0 < 0.2) {
      EXPECT_NEAR(static_cast<double>(s.size()), 6.0 / (delta0 * delta0), 0.25 * 6.0 / (delta0 * delta0)) << delta0;
    }
  }
  // Each square face is two triangles sharing their longest edge: sampled as the square,
  // the bilinear grid of ConvexPolyhedron, exactly 1/delta0^2 particles a face.
  const SurfaceSamples grid = cube.sampleSurface(0.05);
  EXPECT_EQ(grid.size(), 6u * 400u);
  expectSpacing(grid, 0.05, 0.7, 1.001);  // 0.707 delta0 across the cube's edges
  // With a vertex added on the edge 0-1 the bottom face is a trapezoid pair and a lone
  // triangle, the front face two triangles that pair with nothing: still sampled, areas
  // still exact.
  MeshData cut = unitCube();
  cut.vertices.push_back({0.5, 0.0, 0.0});  // on the bottom edge 0-1 ...
  cut.triangles[0] = {0, 3, 2};             // ... splitting triangle (0 2 1) of the bottom face
  cut.triangles[1] = {0, 2, 8};
  cut.triangles.push_back({8, 2, 1});
  cut.triangles[4] = {0, 8, 5};  // and the front triangle (0 1 5) that shares edge 0-1
  cut.triangles.push_back({8, 1, 5});
  const TriangleMesh cutCube = build(cut, "cut cube");
  const SurfaceSamples sc = cutCube.sampleSurface(0.05);
  EXPECT_NEAR(sc.totalArea(), 6.0, 1e-12);
  expectOnSurfaceAndOutward(cutCube, sc, 0.05, 1e-12);
  const TriangleMesh u = build(voxelSurface(uCells()), "U");
  const SurfaceSamples su = u.sampleSurface(0.1);
  EXPECT_NEAR(su.totalArea(), 22.0, 1e-11);
  expectOnSurfaceAndOutward(u, su, 0.1, 1e-12);
}

TEST(TriangleMesh, SmallTrianglesAreGatheredIntoPatchesOfAboutDeltaSquared)
{
  // 5120 triangles of about 0.0025 each; delta0 = 0.2 asks for about 320 particles, not one
  // per triangle.
  const TriangleMesh ball = build(icosphere(4, 1.0));
  const double delta0 = 0.2;
  const SurfaceSamples s = ball.sampleSurface(delta0);
  EXPECT_NEAR(s.totalArea(), ball.surfaceArea(), 1e-12 * ball.surfaceArea());
  const double expected = ball.surfaceArea() / (delta0 * delta0);
  EXPECT_GT(static_cast<double>(s.size()), 0.7 * expected);
  EXPECT_LT(static_cast<double>(s.size()), 1.6 * expected);
  expectOnSurfaceAndOutward(ball, s, delta0, 1e-12);
  expectSpacing(s, delta0, 0.2, 1.5);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d x = toEigen(s.position[i]), n = toEigen(s.normal[i]);
    EXPECT_GT(n.dot(x.normalized()), 0.99) << "patch normal off the sphere's at particle " << i;
  }
}

TEST(TriangleMesh, DistancesOfAnIcosphereAgainstADenseSampling)
{
  const TriangleMesh ball = build(icosphere(2, 1.0));
  const SurfaceSamples dense = ball.sampleSurface(0.02);
  std::vector<Eigen::Vector3d> points;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 60; ++k) points.push_back({u(rng), u(rng), u(rng)});
  expectDistanceAgainstSamples(ball, dense, 0.03, points);
}

TEST(TriangleMesh, AHollowBallIsASolidWithACavity)
{
  MeshData outer = icosphere(2, 1.0), inner = icosphere(2, 0.5);
  const int base = static_cast<int>(outer.vertices.size());
  for (const auto& v : inner.vertices) outer.vertices.push_back(v);
  for (const auto& t : inner.triangles) outer.triangles.push_back({base + t[0], base + t[2], base + t[1]});
  const TriangleMesh shell = build(outer, "shell");
  EXPECT_NEAR(shell.massProperties().volume, coneVolume(icosphere(2, 1.0)) - coneVolume(icosphere(2, 0.5)), 1e-12);
  EXPECT_FALSE(shell.inside({0, 0, 0}));
  EXPECT_TRUE(shell.inside({0.75, 0, 0}));
}

// ----- the checks of construction -----

TEST(TriangleMesh, RejectsAnEmptyMesh)
{
  const std::string e = errorOf([] { TriangleMesh({}, {}, "empty.stl"); });
  EXPECT_NE(e.find("'empty.stl'"), std::string::npos) << e;
  EXPECT_NE(e.find("no triangles"), std::string::npos) << e;
}

TEST(TriangleMesh, RejectsANonFiniteVertexNamingTheTriangle)
{
  MeshData m = unitCube();
  m.vertices[6] = {1, std::numeric_limits<double>::quiet_NaN(), 1};
  const std::string e = errorOf([&] { build(m, "nan.stl"); });
  EXPECT_NE(e.find("'nan.stl'"), std::string::npos) << e;
  EXPECT_NE(e.find("triangle 2 "), std::string::npos) << e;  // the first that uses vertex 6
  EXPECT_NE(e.find("nan"), std::string::npos) << e;
  EXPECT_NE(e.find("not a finite number"), std::string::npos) << e;
}

TEST(TriangleMesh, RejectsAnIndexOutOfRange)
{
  MeshData m = unitCube();
  m.triangles[5][1] = 8;
  const std::string e = errorOf([&] { build(m); });
  EXPECT_NE(e.find("triangle 5 "), std::string::npos) << e;
  EXPECT_NE(e.find("vertex 8, but there are 8"), std::string::npos) << e;
}

TEST(TriangleMesh, RejectsADegenerateTriangle)
{
  MeshData m = unitCube();
  m.vertices.push_back({0.5, 0.5, 1.0});  // the middle of the top diagonal 4-6
  m.triangles.push_back({4, 8, 6});       // zero area
  const std::string e = errorOf([&] { build(m, "flat.stl"); });
  EXPECT_NE(e.find("'flat.stl'"), std::string::npos) << e;
  EXPECT_NE(e.find("triangle 12 [(0 0 1) (0.5 0.5 1) (1 1 1)] is degenerate"), std::string::npos) << e;
  // Two vertices welded into one.
  MeshData w = unitCube();
  w.vertices.push_back({1.0, 1e-12, 1.0});
  w.triangles.push_back({5, 8, 6});
  const std::string ew = errorOf([&] { build(w); });
  EXPECT_NE(ew.find("triangle 12 "), std::string::npos) << ew;
  EXPECT_NE(ew.find("same point"), std::string::npos) << ew;
}

TEST(TriangleMesh, RejectsAnOpenMeshNamingTheEdge)
{
  MeshData m = unitCube();
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);  // no top face
  const std::string e = errorOf([&] { build(m, "open.stl"); });
  EXPECT_NE(e.find("'open.stl'"), std::string::npos) << e;
  EXPECT_NE(e.find("not closed"), std::string::npos) << e;
  // The first triangle with an edge on the hole: of the front face (0 1 5) (0 5 4), now
  // triangles 2 and 3, only 3 reaches the top, along its edge 5-4.
  EXPECT_NE(e.find("edge (1 0 1) - (0 0 1) of triangle 3 [(0 0 0) (1 0 1) (0 0 1)]"), std::string::npos) << e;
}

TEST(TriangleMesh, RejectsAnEdgeSharedByFourTriangles)
{
  // Two cubes touching along the edge x = y = 1.
  const auto m = voxelSurface({{0, 0, 0}, {1, 1, 0}});
  const std::string e = errorOf([&] { build(m, "touching.stl"); });
  EXPECT_NE(e.find("shared by 4 triangles"), std::string::npos) << e;
  EXPECT_NE(e.find("not a manifold"), std::string::npos) << e;
}

TEST(TriangleMesh, RejectsOneReversedTriangleNamingIt)
{
  MeshData m = icosphere(1);
  std::swap(m.triangles[17][1], m.triangles[17][2]);
  const std::string e = errorOf([&] { build(m, "reversed.stl"); });
  EXPECT_NE(e.find("'reversed.stl'"), std::string::npos) << e;
  EXPECT_NE(e.find("inconsistent"), std::string::npos) << e;
  EXPECT_NE(e.find("triangle 17 looks reversed"), std::string::npos) << e;
}

TEST(TriangleMesh, RejectsAnInwardMeshSayingToFlipIt)
{
  MeshData m = unitCube();
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const std::string e = errorOf([&] { build(m, "inward.stl"); });
  EXPECT_NE(e.find("'inward.stl'"), std::string::npos) << e;
  EXPECT_NE(e.find("oriented inward"), std::string::npos) << e;
  EXPECT_NE(e.find("flip"), std::string::npos) << e;
  EXPECT_NE(e.find("triangle 0 [(0 0 0) (1 1 0) (0 1 0)]"), std::string::npos) << e;
}

TEST(TriangleMesh, RejectsAnInwardPieceBesideAnOutwardOne)
{
  MeshData a = icosphere(1), b = icosphere(1, 1.0, {3, 0, 0});
  const int base = static_cast<int>(a.vertices.size());
  const int first = static_cast<int>(a.triangles.size());
  for (const auto& v : b.vertices) a.vertices.push_back(v);
  for (const auto& t : b.triangles) a.triangles.push_back({base + t[0], base + t[2], base + t[1]});
  const std::string e = errorOf([&] { build(a, "two.stl"); });
  EXPECT_NE(e.find("oriented inward"), std::string::npos) << e;
  EXPECT_NE(e.find("triangle " + std::to_string(first) + " "), std::string::npos) << e;
  EXPECT_NE(e.find("flip"), std::string::npos) << e;
}

TEST(TriangleMesh, RejectsOverlappingPieces)
{
  MeshData a = icosphere(1), b = icosphere(1, 0.5, {0.2, 0, 0});
  const int base = static_cast<int>(a.vertices.size());
  for (const auto& v : b.vertices) a.vertices.push_back(v);
  for (const auto& t : b.triangles) a.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  const std::string e = errorOf([&] { build(a, "nested.stl"); });
  EXPECT_NE(e.find("inside, on or across another piece"), std::string::npos) << e;
}

TEST(TriangleMesh, RejectsBadSamplingSpacing)
{
  const TriangleMesh cube = build(unitCube(), "cube");
  EXPECT_NE(errorOf([&] { cube.sampleSurface(0.0); }).find("'cube'"), std::string::npos);
  EXPECT_NE(errorOf([&] { cube.sampleSurface(1e-6); }).find("units"), std::string::npos);
}
