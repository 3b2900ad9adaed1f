// Face sampling: the bilinear grid of a quadrilateral, the bands of other polygons; exact
// areas, particles inside the face, about one per delta0^2, no clusters near the centroid.
#include "geometry/PolygonSampling.hpp"

#include "ShapeChecks.hpp"

#include <numbers>

using namespace gcsph;
using namespace gcsph::geometry;
using namespace gcsph::geometry::test;

namespace {

Polygon regularPolygon(int n, double r, const Eigen::Vector3d& c = Eigen::Vector3d::Zero())
{
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double phi = 2 * std::numbers::pi * i / n;
    p.push_back(c + Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), 0.0));
  }
  return p;
}

// Inside a convex polygon counter-clockwise around +z, in the plane z = z0.
bool onPolygon(const Polygon& p, const Vec3d& x)
{
  if (std::abs(x.z - p[0].z()) > 1e-14) return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d e = p[(i + 1) % p.size()] - p[i];
    if (e.x() * (x.y - p[i].y()) - e.y() * (x.x - p[i].x()) < -1e-14) return false;
  }
  return true;
}

}  // namespace

TEST(PolygonSampling, UnitSquareIsAGridOfCellCentres)
{
  const Polygon sq{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  SurfaceSamples s;
  sampleQuadrilateral(sq, Eigen::Vector3d::UnitZ(), 0.1, s);
  ASSERT_EQ(s.size(), 100u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.area[i], 0.01, 1e-16);
    // Cell centres: odd multiples of 0.05.
    const double i10 = 10 * s.position[i].x - 0.5;
    const double j10 = 10 * s.position[i].y - 0.5;
    EXPECT_NEAR(i10, std::round(i10), 1e-12);
    EXPECT_NEAR(j10, std::round(j10), 1e-12);
    EXPECT_EQ(s.normal[i], (Vec3d{0, 0, 1}));
  }
}

TEST(PolygonSampling, TrapezoidAreasAreExact)
{
  const Polygon q{{0, 0, 0}, {3, 0, 0}, {2, 1, 0}, {1, 1, 0}};
  SurfaceSamples s;
  samplePolygon(q, Eigen::Vector3d::UnitZ(), 0.13, s);
  EXPECT_NEAR(s.totalArea(), 2.0, 1e-13);
  for (const auto& x : s.position) EXPECT_TRUE(onPolygon(q, x));
}

TEST(PolygonSampling, TrapezoidRowsKeepTheSpacingWhereItNarrows)
{
  // Parallel sides 2 and 1: a fixed bilinear grid of 20 x 10 would put the particles of the
  // short side 0.05 = delta0/2 apart; rows along the parallel sides keep about delta0. The
  // same with the vertices listed from another corner (rows then along p1p2, p0p3).
  const Polygon q{{0, 0, 0}, {2, 0, 0}, {1.5, 1, 0}, {0.5, 1, 0}};
  const Polygon turned{q[1], q[2], q[3], q[0]};
  for (const Polygon& p : {q, turned}) {
    SurfaceSamples s;
    sampleQuadrilateral(p, Eigen::Vector3d::UnitZ(), 0.1, s);
    EXPECT_NEAR(s.totalArea(), 1.5, 1e-13);
    expectSpacing(s, 0.1, 0.7, 1.3);
  }
}

TEST(PolygonSampling, BandsTileRegularPolygonsAndTriangles)
{
  for (int n : {3, 5, 6, 12}) {
    const double r = 1.0;
    const Polygon p = regularPolygon(n, r, {0.3, -0.2, 0.7});
    const double area = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
    for (double delta0 : {0.3, 0.1, 0.04}) {
      SurfaceSamples s;
      samplePolygon(p, Eigen::Vector3d::UnitZ(), delta0, s);
      EXPECT_NEAR(s.totalArea(), area, 1e-12 * area) << n << " " << delta0;
      for (const auto& x : s.position) EXPECT_TRUE(onPolygon(p, x)) << n;
      if (delta0 < 0.2) {
        const double perParticle = area / s.size() / (delta0 * delta0);
        EXPECT_GT(perParticle, 0.7) << n << " " << delta0;
        EXPECT_LT(perParticle, 1.4) << n << " " << delta0;
      }
    }
  }
}

TEST(PolygonSampling, TwelveGonHasNoClusterAtItsCentre)
{
  // A fan of 12 triangles meshed each on its own would put 12 particles within about
  // delta0 of the centre; the bands keep them apart.
  const Polygon p = regularPolygon(12, 1.25e-3);
  const double delta0 = 1.25e-3 / 10;
  SurfaceSamples s;
  samplePolygon(p, Eigen::Vector3d::UnitZ(), delta0, s);
  expectSpacing(s, delta0, 0.45, 1.3);
}

TEST(PolygonSampling, ATinyFaceGetsOneParticle)
{
  const Polygon p = regularPolygon(6, 0.01);
  SurfaceSamples s;
  samplePolygon(p, Eigen::Vector3d::UnitZ(), 1.0, s);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s.area[0], 1.5 * std::sqrt(3.0) * 1e-4, 1e-16);
  EXPECT_NEAR(norm(s.position[0]), 0.0, 1e-15);
}
