// Clipping, differences and unions of convex polygons, and projected hulls.
#include "geometry/PolygonClipping.hpp"

#include <gtest/gtest.h>

using namespace gcsph::geometry;

namespace {

const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();

Polygon square(double x0, double y0, double x1, double y1)
{
  return {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
}

double totalArea(const std::vector<Polygon>& ps)
{
  double a = 0.0;
  for (const auto& p : ps) a += areaCentroid(p, ez).area;
  return a;
}

}  // namespace

TEST(PolygonClipping, ClipKeepsTheHalfPlane)
{
  const Polygon c = clipPolygon(square(0, 0, 1, 1), Eigen::Vector3d(1, 1, 0), 1.0);  // x + y <= 1
  EXPECT_NEAR(areaCentroid(c, ez).area, 0.5, 1e-15);
  EXPECT_TRUE(clipPolygon(square(0, 0, 1, 1), Eigen::Vector3d(1, 0, 0), -0.5).empty());
}

TEST(PolygonClipping, DifferenceOfOverlappingSquares)
{
  const Polygon p = square(0, 0, 2, 2);
  const Polygon q = square(1, 1, 3, 3);
  const std::vector<Polygon> d = subtractConvex(p, q, ez, 1e-12);
  EXPECT_NEAR(totalArea(d), 3.0, 1e-14);
  // The pieces are disjoint and outside q: their centroids are outside q, and they add up
  // with p and q to the union.
  for (const auto& piece : d) {
    const Eigen::Vector3d c = areaCentroid(piece, ez).centroid;
    EXPECT_FALSE(c.x() > 1 && c.y() > 1);
  }
  EXPECT_NEAR(totalArea(subtractConvex(p, square(0.5, 0.5, 1.5, 1.5), ez, 1e-12)), 3.0, 1e-14);
}

TEST(PolygonClipping, TouchingAndCoveringSquares)
{
  const Polygon p = square(0, 0, 1, 1);
  const std::vector<Polygon> touch = subtractConvex(p, square(1, 0, 2, 1), ez, 1e-12);
  ASSERT_EQ(touch.size(), 1u);
  EXPECT_NEAR(areaCentroid(touch[0], ez).area, 1.0, 1e-15);
  EXPECT_TRUE(subtractConvex(p, square(0, 0, 1, 1), ez, 1e-12).empty());
  EXPECT_TRUE(subtractConvex(p, square(-1, -1, 2, 2), ez, 1e-12).empty());
}

TEST(PolygonClipping, UnionArea)
{
  // Two overlapping squares and one disjoint: 4 + 4 - 1 + 1.
  const std::vector<Polygon> ps{square(0, 0, 2, 2), square(1, 1, 3, 3), square(5, 5, 6, 6)};
  EXPECT_NEAR(unionArea(ps, ez, 1e-12), 8.0, 1e-14);
  // A plus sign from a horizontal and a vertical bar: 3 + 3 - 1.
  EXPECT_NEAR(unionArea({square(0, 1, 3, 2), square(1, 0, 2, 3)}, ez, 1e-12), 5.0, 1e-14);
}

TEST(PolygonClipping, ProjectedHullOfACube)
{
  std::vector<Eigen::Vector3d> cube;
  for (int i = 0; i < 8; ++i) cube.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const Polygon h = projectedConvexHull(cube, ez);
  EXPECT_EQ(h.size(), 4u);
  EXPECT_NEAR(areaCentroid(h, ez).area, 1.0, 1e-15);  // positive: counter-clockwise around z
  const Eigen::Vector3d d = Eigen::Vector3d(1, 1, 1).normalized();
  const Polygon hd = projectedConvexHull(cube, d);
  EXPECT_EQ(hd.size(), 6u);
  EXPECT_NEAR(areaCentroid(hd, d).area, std::sqrt(3.0), 1e-14);  // the cube's shadow along its diagonal
}
