// The analytic sphere: closed-form mass properties and projected area (the paper's
// A_ref), exact sampled area, particles on the surface with outward normals at near
// uniform spacing, distances, and the errors on bad input.
#include "geometry/Sphere.hpp"

#include "ShapeChecks.hpp"

#include <numbers>
#include <random>

using namespace gcsph;
using namespace gcsph::geometry;
using namespace gcsph::geometry::test;

TEST(Sphere, MassPropertiesAreTheClosedForms)
{
  const double r = 1.25e-3;
  const Sphere s({1.0, -2.0, 0.5}, r);
  const MassProperties m = s.massProperties();
  const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(m.volume, v, 1e-15 * v);
  EXPECT_NEAR((m.centre - Eigen::Vector3d(1.0, -2.0, 0.5)).norm(), 0.0, 1e-15);
  const Eigen::Matrix3d expected = 0.4 * v * r * r * Eigen::Matrix3d::Identity();
  EXPECT_NEAR((m.inertia - expected).norm(), 0.0, 1e-12 * expected.norm());
}

TEST(Sphere, ProjectedAreaIsPiRSquaredAsThePapersReference)
{
  // Section 4.2 of the paper: A_ref = 4.909e-6 m^2 for r = 1.25e-3 m.
  const Sphere s({0, 0, 0}, 1.25e-3);
  EXPECT_NEAR(s.projectedArea({0, 0, 1}), 4.909e-6, 5e-10);
  EXPECT_DOUBLE_EQ(s.projectedArea({1, 2, 3}), std::numbers::pi * 1.25e-3 * 1.25e-3);
  EXPECT_NE(errorOf([&] { s.projectedArea({0, 0, 0}); }).find("non-zero"), std::string::npos);
}

TEST(Sphere, SampledAreasAddUpToFourPiRSquared)
{
  const double r = 0.5;
  const Sphere s({0.1, 0.2, 0.3}, r);
  for (double delta0 : {r / 4, r / 10, r / 25}) {
    const SurfaceSamples p = s.sampleSurface(delta0);
    const double exact = 4.0 * std::numbers::pi * r * r;
    EXPECT_NEAR(s.surfaceArea(), exact, 1e-14 * exact);
    EXPECT_NEAR(p.totalArea(), exact, 1e-12 * exact) << "delta0 " << delta0;
    // About one particle per delta0^2 of surface.
    EXPECT_GT(p.size(), 0.8 * exact / (delta0 * delta0));
    EXPECT_LT(p.size(), 1.25 * exact / (delta0 * delta0));
    expectOnSurfaceAndOutward(s, p, delta0, 1e-12);
  }
}

TEST(Sphere, SpacingIsNearUniform)
{
  const double r = 1.0;
  const Sphere s({0, 0, 0}, r);
  for (double delta0 : {r / 5, r / 12}) expectSpacing(s.sampleSurface(delta0), delta0, 0.6, 1.3);
}

TEST(Sphere, InsideAndSignedDistance)
{
  const Eigen::Vector3d c(1, 2, 3);
  const Sphere s(c, 2.0);
  EXPECT_DOUBLE_EQ(s.signedDistance(c), -2.0);
  EXPECT_DOUBLE_EQ(s.signedDistance(c + Eigen::Vector3d(0, 5, 0)), 3.0);
  EXPECT_TRUE(s.inside(c + Eigen::Vector3d(1.9, 0, 0)));
  EXPECT_FALSE(s.inside(c + Eigen::Vector3d(1.2, 1.2, 1.2)));  // |.| = 2.078
  const SurfacePoint sp = s.closestSurfacePoint(c + Eigen::Vector3d(3, 4, 0));
  EXPECT_NEAR((sp.point - (c + Eigen::Vector3d(1.2, 1.6, 0))).norm(), 0.0, 1e-14);
  EXPECT_NEAR((sp.normal - Eigen::Vector3d(0.6, 0.8, 0)).norm(), 0.0, 1e-14);
  EXPECT_DOUBLE_EQ(sp.signedDistance, 3.0);
  // Inside, the normal still points out of the solid.
  const SurfacePoint in = s.closestSurfacePoint(c + Eigen::Vector3d(0, 0, -1));
  EXPECT_NEAR((in.normal - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-14);
  EXPECT_DOUBLE_EQ(in.signedDistance, -1.0);
  const Aabb box = s.boundingBox();
  EXPECT_EQ(box.min, Eigen::Vector3d(-1, 0, 1));
  EXPECT_EQ(box.max, Eigen::Vector3d(3, 4, 5));
}

TEST(Sphere, BadInputIsAnError)
{
  EXPECT_NE(errorOf([] { Sphere({0, 0, 0}, 0.0); }).find("radius 0 must be positive"), std::string::npos);
  EXPECT_NE(errorOf([] { Sphere({0, 0, 0}, -1.0); }).find("must be positive"), std::string::npos);
  EXPECT_NE(errorOf([] { Sphere({0, 0, 0}, std::nan("")); }).find("must be positive"), std::string::npos);
  const Sphere s({0, 0, 0}, 1.0);
  EXPECT_NE(errorOf([&] { s.sampleSurface(0.0); }).find("delta0 = 0 must be positive"), std::string::npos);
  EXPECT_NE(errorOf([&] { s.sampleSurface(-0.1); }).find("must be positive"), std::string::npos);
  EXPECT_NE(errorOf([&] { s.sampleSurface(std::nan("")); }).find("must be positive"), std::string::npos);
  EXPECT_NE(errorOf([&] { s.sampleSurface(1e-6); }).find("check the units"), std::string::npos);
}
