// ConvexPolyhedron: inside tests and signed distances of a moved box against the box's
// own closed forms in its frame, mass properties and projected areas of the moved box,
// sampled faces, and every validation error.
#include "geometry/ConvexPolyhedron.hpp"

#include "ShapeChecks.hpp"
#include "geometry/PolygonClipping.hpp"

#include <random>

using namespace gcsph;
using namespace gcsph::geometry;
using namespace gcsph::geometry::test;

namespace {

// The unit cube [0,1]^3 written out by hand, faces counter-clockwise seen from outside.
std::vector<Eigen::Vector3d> cubeVertices()
{
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
}
std::vector<std::vector<int>> cubeFaces()
{
  return {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
}

// A box of half extents h, rotated and moved: x_world = R x_local + t.
struct MovedBox {
  Eigen::Vector3d h{0.5, 0.2, 0.35};
  Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  Eigen::Vector3d t{0.3, -1.0, 2.0};

  ConvexPolyhedron polyhedron() const
  {
    std::vector<Eigen::Vector3d> v = cubeVertices();
    for (auto& x : v) x = R * (2.0 * h.cwiseProduct(x - Eigen::Vector3d::Constant(0.5))) + t;
    return ConvexPolyhedron(v, cubeFaces(), "moved box");
  }
  Eigen::Vector3d local(const Eigen::Vector3d& x) const { return R.transpose() * (x - t); }
  // The box's signed distance in closed form (outside: distance to the box; inside: minus
  // the distance to the nearest face).
  double sdf(const Eigen::Vector3d& x) const
  {
    const Eigen::Vector3d q = local(x).cwiseAbs() - h;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
};

}  // namespace

TEST(ConvexPolyhedron, InsideAndSignedDistanceMatchTheBoxClosedForm)
{
  const MovedBox b;
  const ConvexPolyhedron p = b.polyhedron();
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int insideCount = 0;
  for (int k = 0; k < 4000; ++k) {
    const Eigen::Vector3d x = b.t + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double exact = b.sdf(x);
    if (std::abs(exact) < 1e-9) continue;
    const bool in = (b.local(x).cwiseAbs() - b.h).maxCoeff() < 0.0;
    EXPECT_EQ(p.inside(x), in) << x.transpose();
    insideCount += in;
    EXPECT_NEAR(p.signedDistance(x), exact, 1e-12) << x.transpose();
    const SurfacePoint sp = p.closestSurfacePoint(x);
    EXPECT_NEAR(sp.signedDistance, exact, 1e-12);
    EXPECT_NEAR((x - sp.point).norm(), std::abs(exact), 1e-12);
    EXPECT_NEAR(b.sdf(sp.point), 0.0, 1e-12);
    EXPECT_NEAR(sp.normal.norm(), 1.0, 1e-12);
    // The normal is the gradient of the signed distance.
    const double e = 1e-6;
    const Eigen::Vector3d g(
        (b.sdf(x + e * Eigen::Vector3d::UnitX()) - b.sdf(x - e * Eigen::Vector3d::UnitX())) / (2 * e),
        (b.sdf(x + e * Eigen::Vector3d::UnitY()) - b.sdf(x - e * Eigen::Vector3d::UnitY())) / (2 * e),
        (b.sdf(x + e * Eigen::Vector3d::UnitZ()) - b.sdf(x - e * Eigen::Vector3d::UnitZ())) / (2 * e));
    if (std::abs(g.norm() - 1.0) < 1e-6) {
      EXPECT_NEAR((sp.normal - g).norm(), 0.0, 1e-5) << x.transpose();
    }
  }
  // The box fills 0.07 of the sampling cube's volume 8: the test saw both sides.
  EXPECT_GT(insideCount, 100);
}

TEST(ConvexPolyhedron, MassPropertiesOfAMovedBox)
{
  const MovedBox b;
  const MassProperties m = b.polyhedron().massProperties();
  const Eigen::Vector3d l = 2.0 * b.h;
  const double v = l.prod();
  EXPECT_NEAR(m.volume, v, 1e-14);
  EXPECT_NEAR((m.centre - b.t).norm(), 0.0, 1e-14);
  const Eigen::Vector3d d(l.y() * l.y() + l.z() * l.z(), l.x() * l.x() + l.z() * l.z(), l.x() * l.x() + l.y() * l.y());
  const Eigen::Matrix3d expected = b.R * (v / 12.0 * d).asDiagonal() * b.R.transpose();
  EXPECT_NEAR((m.inertia - expected).norm(), 0.0, 1e-14);
}

TEST(ConvexPolyhedron, ProjectedAreaOfAMovedBoxAndItsShadow)
{
  const MovedBox b;
  const ConvexPolyhedron p = b.polyhedron();
  const Eigen::Vector3d l = 2.0 * b.h;
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d dl = (b.R.transpose() * d).cwiseAbs();
    const double exact = dl.x() * l.y() * l.z() + dl.y() * l.x() * l.z() + dl.z() * l.x() * l.y();
    EXPECT_NEAR(p.projectedArea(3.0 * d), exact, 1e-14);
    // The shadow polygon (convex hull of the projected vertices) has the same area.
    EXPECT_NEAR(areaCentroid(p.shadow(d), d).area, exact, 1e-14);
  }
  EXPECT_NE(errorOf([&] { p.projectedArea({0, 0, 0}); }).find("non-zero"), std::string::npos);
}

TEST(ConvexPolyhedron, SampledFacesCoverTheSurface)
{
  const MovedBox b;
  const ConvexPolyhedron p = b.polyhedron();
  const Eigen::Vector3d l = 2.0 * b.h;
  const double exact = 2.0 * (l.x() * l.y() + l.y() * l.z() + l.x() * l.z());
  EXPECT_NEAR(p.surfaceArea(), exact, 1e-14);
  for (double delta0 : {0.3, 0.05, 0.013}) {
    const SurfaceSamples s = p.sampleSurface(delta0);
    EXPECT_NEAR(s.totalArea(), exact, 1e-12 * exact) << "delta0 " << delta0;
    expectOnSurfaceAndOutward(p, s, delta0, 1e-12);
  }
  EXPECT_NE(errorOf([&] { p.sampleSurface(0.0); }).find("must be positive"), std::string::npos);
  EXPECT_NE(errorOf([&] { p.sampleSurface(-1.0); }).find("must be positive"), std::string::npos);
}

TEST(ConvexPolyhedron, BoundingBoxEdgesAndTransform)
{
  const ConvexPolyhedron cube(cubeVertices(), cubeFaces(), "cube");
  EXPECT_EQ(cube.edges().size(), 12u);
  EXPECT_EQ(cube.boundingBox().min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(cube.boundingBox().max, Eigen::Vector3d(1, 1, 1));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(1, 2, 3);
  const ConvexPolyhedron moved = cube.transformed(pose);
  EXPECT_NEAR((moved.massProperties().centre - Eigen::Vector3d(1.5, 2.5, 3.5)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(moved.inside({1.5, 2.5, 3.5}));
  EXPECT_FALSE(moved.inside({0.5, 0.5, 0.5}));
}

TEST(ConvexPolyhedron, NonPlanarFaceIsAnError)
{
  auto v = cubeVertices();
  v[6].z() = 1.05;  // lifts one corner of the top face
  const std::string e = errorOf([&] { ConvexPolyhedron(v, cubeFaces(), "bent cube"); });
  EXPECT_NE(e.find("'bent cube'"), std::string::npos) << e;
  EXPECT_NE(e.find("is not planar"), std::string::npos) << e;
}

TEST(ConvexPolyhedron, OpenSurfaceIsAnError)
{
  auto f = cubeFaces();
  f.pop_back();
  const std::string e = errorOf([&] { ConvexPolyhedron(cubeVertices(), f); });
  EXPECT_NE(e.find("not closed"), std::string::npos) << e;
}

TEST(ConvexPolyhedron, InconsistentOrClockwiseOrderIsAnError)
{
  auto f = cubeFaces();
  std::reverse(f[1].begin(), f[1].end());
  EXPECT_NE(errorOf([&] { ConvexPolyhedron(cubeVertices(), f); }).find("same direction"), std::string::npos);
  auto all = cubeFaces();
  for (auto& face : all) std::reverse(face.begin(), face.end());
  EXPECT_NE(errorOf([&] { ConvexPolyhedron(cubeVertices(), all); }).find("clockwise"), std::string::npos);
}

TEST(ConvexPolyhedron, NonConvexSolidIsAnError)
{
  // A cube with a V-shaped valley cut along y into its top: planar convex faces, closed,
  // outward, but not convex.
  const std::vector<Eigen::Vector3d> v{{0, 0, 0}, {0.5, 0, 0},   {1, 0, 0}, {1, 1, 0}, {0.5, 1, 0},   {0, 1, 0},
                                       {0, 0, 1}, {0.5, 0, 0.5}, {1, 0, 1}, {1, 1, 1}, {0.5, 1, 0.5}, {0, 1, 1}};
  const std::vector<std::vector<int>> f{{0, 5, 4, 3, 2, 1}, {0, 1, 7, 6}, {1, 2, 8, 7},   {5, 11, 10, 4}, {4, 10, 9, 3},
                                        {0, 6, 11, 5},      {2, 3, 9, 8}, {6, 7, 10, 11}, {7, 8, 9, 10}};
  const std::string e = errorOf([&] { ConvexPolyhedron(v, f, "valley"); });
  EXPECT_NE(e.find("is not convex: vertex"), std::string::npos) << e;
  EXPECT_NE(e.find("compound"), std::string::npos) << e;
}

TEST(ConvexPolyhedron, MalformedFacesAreErrors)
{
  auto f = cubeFaces();
  f[0] = {0, 3, 2, 9};
  EXPECT_NE(errorOf([&] { ConvexPolyhedron(cubeVertices(), f); }).find("refers to vertex 9"), std::string::npos);
  f = cubeFaces();
  f[0] = {0, 3, 3, 1};
  EXPECT_NE(errorOf([&] { ConvexPolyhedron(cubeVertices(), f); }).find("twice"), std::string::npos);
  auto v = cubeVertices();
  v.emplace_back(5, 5, 5);
  EXPECT_NE(errorOf([&] { ConvexPolyhedron(v, cubeFaces()); }).find("vertex 8 belongs to no face"), std::string::npos);
  EXPECT_NE(errorOf([&] {
              ConvexPolyhedron({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}});
            }).find("at least 4"),
            std::string::npos);
  // An L-shaped face is not convex.
  const std::vector<Eigen::Vector3d> lv{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0},
                                        {0, 0, 1}, {2, 0, 1}, {2, 1, 1}, {1, 1, 1}, {1, 2, 1}, {0, 2, 1}};
  std::vector<std::vector<int>> lf{{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
  for (int i = 0; i < 6; ++i) lf.push_back({i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6});
  EXPECT_NE(errorOf([&] { ConvexPolyhedron(lv, lf, "L prism"); }).find("is not convex at vertex"), std::string::npos);
}
