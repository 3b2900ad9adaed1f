// The prism and cuboid builders: mass properties, surface and projected areas against
// closed forms, sampled areas and normals, and the errors on bad dimensions.
#include "geometry/PolyhedronBuilders.hpp"

#include "ShapeChecks.hpp"

#include <numbers>

using namespace gcsph;
using namespace gcsph::geometry;
using namespace gcsph::geometry::test;

namespace {

const double pi = std::numbers::pi;

Eigen::Isometry3d somePose()
{
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.3, -1, 0.4).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.01, 0.02, -0.03);
  return pose;
}

}  // namespace

TEST(PolyhedronBuilders, CuboidMassPropertiesAndAreas)
{
  const Eigen::Vector3d l(2.25e-3, 0.75e-3, 1.0e-3);
  const Eigen::Isometry3d pose = somePose();
  const ConvexPolyhedron c = cuboid(l, pose);
  const MassProperties m = c.massProperties();
  const double v = l.prod();
  EXPECT_NEAR(m.volume, v, 1e-14 * v);
  EXPECT_NEAR((m.centre - pose.translation()).norm(), 0.0, 1e-15);
  const Eigen::Vector3d d(l.y() * l.y() + l.z() * l.z(), l.x() * l.x() + l.z() * l.z(), l.x() * l.x() + l.y() * l.y());
  const Eigen::Matrix3d expected = pose.linear() * (v / 12.0 * d).asDiagonal() * pose.linear().transpose();
  EXPECT_NEAR((m.inertia - expected).norm(), 0.0, 1e-12 * expected.norm());
  // Projected areas along the cuboid's own axes are its faces.
  EXPECT_NEAR(c.projectedArea(pose.linear().col(0)), l.y() * l.z(), 1e-12 * v / l.x());
  EXPECT_NEAR(c.projectedArea(pose.linear().col(1)), l.x() * l.z(), 1e-12 * v / l.y());
  EXPECT_NEAR(c.projectedArea(-pose.linear().col(2)), l.x() * l.y(), 1e-12 * v / l.z());
  const double area = 2.0 * (l.x() * l.y() + l.y() * l.z() + l.x() * l.z());
  for (double delta0 : {0.5e-3, 0.25e-3, 0.1e-3}) {
    const SurfaceSamples s = c.sampleSurface(delta0);
    EXPECT_NEAR(s.totalArea(), area, 1e-12 * area);
    expectOnSurfaceAndOutward(c, s, delta0, 1e-15);
  }
}

TEST(PolyhedronBuilders, CuboidSamplingIsTheBilinearGrid)
{
  // 2 x 1 x 0.5 at delta0 = 0.25: every face a grid of 0.25 x 0.25 cells.
  const ConvexPolyhedron c = cuboid({2.0, 1.0, 0.5});
  const SurfaceSamples s = c.sampleSurface(0.25);
  EXPECT_EQ(s.size(), 2u * (8 * 4 + 4 * 2 + 8 * 2));
  for (double a : s.area) EXPECT_NEAR(a, 0.0625, 1e-15);
  expectSpacing(s, 0.25, 0.25 / std::sqrt(2.0) - 1e-12, 1.0 + 1e-12);
}

TEST(PolyhedronBuilders, RegularPrismMassPropertiesAreTheClosedForms)
{
  for (int n : {3, 6, 12}) {
    const double r = 1.25e-3;
    const double len = 1.75e-3;
    const ConvexPolyhedron p = regularPrism(n, r, len);
    const MassProperties m = p.massProperties();
    const double th = 2.0 * pi / n;
    const double a = 0.5 * n * r * r * std::sin(th);                                  // polygon area
    const double j = n * r * r * r * r * std::sin(th) * (2.0 + std::cos(th)) / 12.0;  // its polar moment
    const double v = a * len;
    EXPECT_NEAR(m.volume, v, 1e-13 * v) << n;
    EXPECT_NEAR(m.centre.norm(), 0.0, 1e-15) << n;
    const double izz = j * len;
    const double ixx = 0.5 * j * len + v * len * len / 12.0;  // regular polygon: Ix = Iy = J/2
    const Eigen::Matrix3d expected = Eigen::Vector3d(ixx, ixx, izz).asDiagonal();
    EXPECT_NEAR((m.inertia - expected).norm(), 0.0, 1e-12 * izz) << n;
    EXPECT_NEAR(p.projectedArea({0, 0, 1}), a, 1e-12 * a) << n;
    const double area = 2.0 * a + n * 2.0 * r * std::sin(pi / n) * len;
    EXPECT_NEAR(p.surfaceArea(), area, 1e-13 * area) << n;
    for (double delta0 : {r / 3, r / 8, r / 20}) {
      const SurfaceSamples s = p.sampleSurface(delta0);
      EXPECT_NEAR(s.totalArea(), area, 1e-12 * area) << n << " " << delta0;
      expectOnSurfaceAndOutward(p, s, delta0, 1e-15);
    }
  }
}

TEST(PolyhedronBuilders, RegularPrismAlongAnAxis)
{
  const Eigen::Vector3d axis(1, 1, 0);
  const Eigen::Vector3d centre(0.5, -0.5, 2.0);
  const ConvexPolyhedron p = regularPrism(12, 1.0, 3.0, centre, axis);
  const MassProperties m = p.massProperties();
  EXPECT_NEAR((m.centre - centre).norm(), 0.0, 1e-14);
  const Eigen::Vector3d d = axis.normalized();
  const double j = 12.0 * std::sin(pi / 6) * (2.0 + std::cos(pi / 6)) / 12.0;
  EXPECT_NEAR((m.inertia * d - j * 3.0 * d).norm(), 0.0, 1e-13);  // the axis is a principal axis
  EXPECT_TRUE(p.inside(centre + 1.4 * d));
  EXPECT_FALSE(p.inside(centre + 1.6 * d));
  EXPECT_NEAR(p.signedDistance(centre + 2.5 * d), 1.0, 1e-14);
  // The apothem cos(15 deg) is the distance from the axis to each side face.
  EXPECT_NEAR(p.signedDistance(centre), -std::cos(pi / 12), 1e-14);
}

TEST(PolyhedronBuilders, TrapezoidalPrismMassProperties)
{
  const double a = 2.0, b = 1.0, t = 1.5, len = 0.8;
  const ConvexPolyhedron p = trapezoidalPrism(a, b, t, len);
  const MassProperties m = p.massProperties();
  const double area = 0.5 * (a + b) * t;
  const double yc = t * (a + 2 * b) / (3 * (a + b));
  EXPECT_NEAR(m.volume, area * len, 1e-14);
  EXPECT_NEAR((m.centre - Eigen::Vector3d(0, yc, 0)).norm(), 0.0, 1e-14);
  // Second moment of the trapezoid about its base, moved to the centroid; about the y axis
  // (x^2 over the section): the rectangle of width b plus the two triangles.
  const double ixBase = t * t * t * (a + 3 * b) / 12.0;
  const double ix = ixBase - area * yc * yc;                                     // int (y - yc)^2 dA
  const double iy = (a * a * a + a * a * b + a * b * b + b * b * b) * t / 48.0;  // int x^2 dA
  const double v = area * len;
  const Eigen::Vector3d expected(ix * len + v * len * len / 12.0, iy * len + v * len * len / 12.0, (ix + iy) * len);
  EXPECT_NEAR((m.inertia.diagonal() - expected).norm(), 0.0, 1e-13);
  EXPECT_NEAR(m.inertia(0, 1), 0.0, 1e-14);
  EXPECT_NEAR(m.inertia(0, 2), 0.0, 1e-14);
  EXPECT_NEAR(m.inertia(1, 2), 0.0, 1e-14);
  const double side = std::hypot(0.5 * (a - b), t);
  const double surface = 2 * area + (a + b + 2 * side) * len;
  for (double delta0 : {0.4, 0.1, 0.03}) {
    const SurfaceSamples s = p.sampleSurface(delta0);
    EXPECT_NEAR(s.totalArea(), surface, 1e-12 * surface);
    expectOnSurfaceAndOutward(p, s, delta0, 1e-13);
  }
  // A zero top width gives a triangular prism.
  EXPECT_NEAR(trapezoidalPrism(a, 0.0, t, len).massProperties().volume, 0.5 * a * t * len, 1e-14);
}

TEST(PolyhedronBuilders, BadDimensionsAreErrors)
{
  EXPECT_NE(errorOf([] { regularPrism(12, 0.0, 1.0); }).find("radius = 0 must be positive"), std::string::npos);
  EXPECT_NE(errorOf([] { regularPrism(12, 1.0, -1.0); }).find("length = -1 must be positive"), std::string::npos);
  EXPECT_NE(errorOf([] { regularPrism(2, 1.0, 1.0); }).find("at least 3 sides"), std::string::npos);
  EXPECT_NE(errorOf([] { regularPrism(6, 1.0, 1.0, {0, 0, 0}, {0, 0, 0}); }).find("non-zero"), std::string::npos);
  EXPECT_NE(errorOf([] { cuboid({1.0, 0.0, 1.0}); }).find("y length = 0"), std::string::npos);
  EXPECT_NE(errorOf([] { trapezoidalPrism(0.0, 0.0, 1.0, 1.0); }).find("not both 0"), std::string::npos);
  EXPECT_NE(errorOf([] { trapezoidalPrism(1.0, 0.5, 0.0, 1.0); }).find("height = 0"), std::string::npos);
}
