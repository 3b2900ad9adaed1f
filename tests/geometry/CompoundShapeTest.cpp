// CompoundShape on two unit cubes that share half of a face: the shared half gets no
// particles, distances ignore it, inside tests and mass properties against hand values,
// the shadow as the union of the parts' shadows, and the errors on overlapping or no parts.
#include "geometry/CompoundShape.hpp"

#include "ShapeChecks.hpp"
#include "geometry/PolyhedronBuilders.hpp"

#include <numbers>
#include <random>

using namespace gcsph;
using namespace gcsph::geometry;
using namespace gcsph::geometry::test;

namespace {

Eigen::Isometry3d at(double x, double y, double z)
{
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

// A = [0,1]^3 and B = [1,2] x [0.5,1.5] x [0,1]: they share y in [0.5,1] of the plane x = 1.
CompoundShape twoCubes()
{
  return CompoundShape({cuboid({1, 1, 1}, at(0.5, 0.5, 0.5), "A"), cuboid({1, 1, 1}, at(1.5, 1.0, 0.5), "B")},
                       "two cubes");
}

bool inBox(const Eigen::Vector3d& x, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  return (x.array() <= hi.array()).all() && (x.array() >= lo.array()).all();
}

}  // namespace

TEST(CompoundShape, SharedHalfFaceGetsNoParticles)
{
  const CompoundShape c = twoCubes();
  EXPECT_NEAR(c.surfaceArea(), 12.0 - 2 * 0.5, 1e-14);
  for (double delta0 : {0.3, 0.1, 0.04}) {
    const SurfaceSamples s = c.sampleSurface(delta0);
    EXPECT_NEAR(s.totalArea(), 11.0, 1e-12 * 11.0) << delta0;
    expectOnSurfaceAndOutward(c, s, delta0, 1e-14);
    for (const auto& x : s.position) {
      if (std::abs(x.x - 1.0) < 1e-12) {
        EXPECT_FALSE(x.y > 0.5 && x.y < 1.0) << x.y << " " << x.z;
      }
    }
  }
}

TEST(CompoundShape, InsideAndDistancesIgnoreTheSharedFace)
{
  const CompoundShape c = twoCubes();
  // On the shared half face, in the middle: 0.25 from A's y = 1 and B's y = 0.5 faces.
  EXPECT_NEAR(c.signedDistance({1.0, 0.75, 0.5}), -0.25, 1e-14);
  EXPECT_NEAR(c.signedDistance({0.9, 0.75, 0.5}), -0.25, 1e-14);
  const SurfacePoint sp = c.closestSurfacePoint({1.5, 1.4, 0.5});
  EXPECT_NEAR(sp.signedDistance, -0.1, 1e-14);
  EXPECT_NEAR((sp.normal - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  // Outside, in the notch next to the step: nearest is B's y = 0.5 face 0.1 below.
  EXPECT_NEAR(c.signedDistance({1.5, 0.4, 0.5}), 0.1, 1e-14);

  std::mt19937 rng(99);
  std::uniform_real_distribution<double> ux(-0.5, 2.5), uy(-0.5, 2.0), uz(-0.5, 1.5);
  const SurfaceSamples dense = c.sampleSurface(0.02);
  std::vector<Eigen::Vector3d> probes;
  int in = 0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector3d x(ux(rng), uy(rng), uz(rng));
    const bool brute = inBox(x, {0, 0, 0}, {1, 1, 1}) || inBox(x, {1, 0.5, 0}, {2, 1.5, 1});
    EXPECT_EQ(c.inside(x), brute) << x.transpose();
    EXPECT_EQ(c.signedDistance(x) < 0.0, brute) << x.transpose();
    in += brute;
    if (k < 200) probes.push_back(x);
  }
  EXPECT_GT(in, 200);
  expectDistanceAgainstSamples(c, dense, 0.02, probes);
}

TEST(CompoundShape, MassPropertiesByHand)
{
  const MassProperties m = twoCubes().massProperties();
  EXPECT_NEAR(m.volume, 2.0, 1e-14);
  EXPECT_NEAR((m.centre - Eigen::Vector3d(1.0, 0.75, 0.5)).norm(), 0.0, 1e-14);
  // Each cube 1/6 about its centre, moved by d = (-+0.5, -+0.25, 0):
  // V (|d|^2 1 - d d^T) = [[1/16, 1/8, 0], [1/8, 1/4, 0], [0, 0, 5/16]] each.
  Eigen::Matrix3d expected;
  expected << 1.0 / 3 + 2.0 / 16, -2.0 / 8, 0, -2.0 / 8, 1.0 / 3 + 2.0 / 4, 0, 0, 0, 1.0 / 3 + 2 * 5.0 / 16;
  EXPECT_NEAR((m.inertia - expected).norm(), 0.0, 1e-14) << m.inertia;
}

TEST(CompoundShape, ProjectedAreaIsTheUnionOfShadows)
{
  const CompoundShape c = twoCubes();
  EXPECT_NEAR(c.projectedArea({1, 0, 0}), 1.5, 1e-14);  // the shadows overlap by half
  EXPECT_NEAR(c.projectedArea({0, 0, -1}), 2.0, 1e-14);
  EXPECT_NEAR(c.projectedArea({0, 1, 0}), 2.0, 1e-14);
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0.3, 0.2), Eigen::Vector3d(-0.4, 1, 0.7)}) {
    const Eigen::Vector3d u = d.normalized();
    const double raster = rasterShadowArea(c.parts(), u, 600);
    EXPECT_NEAR(c.projectedArea(d), raster, 0.005 * raster) << d.transpose();
  }
}

TEST(CompoundShape, OverlappingOrMissingPartsAreErrors)
{
  const std::string e = errorOf([] {
    CompoundShape({cuboid({1, 1, 1}, at(0.5, 0.5, 0.5), "A"), cuboid({1, 1, 1}, at(1.0, 0.5, 0.5), "B")}, "bad");
  });
  EXPECT_NE(e.find("compound 'bad': parts 0 ('A') and 1 ('B') overlap by at least 0.5"), std::string::npos) << e;
  // A rotated cube poking 0.05 into a face of another.
  Eigen::Isometry3d tilted = at(0.5, 0.5, 1.5 + 0.5 * std::sqrt(2.0) - 0.5 - 0.05);
  tilted.linear() = Eigen::AngleAxisd(0.25 * std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NE(errorOf([&] {
              CompoundShape({cuboid({1, 1, 1}, at(0.5, 0.5, 0.5)), cuboid({1, 1, 1}, tilted)});
            }).find("overlap"),
            std::string::npos);
  // Touching along an edge only, or face to face, is fine.
  EXPECT_EQ(errorOf([] {
              CompoundShape({cuboid({1, 1, 1}, at(0.5, 0.5, 0.5)), cuboid({1, 1, 1}, at(1.5, 1.5, 0.5))});
            }),
            "no error");
  EXPECT_EQ(errorOf([] { twoCubes(); }), "no error");
  EXPECT_NE(errorOf([] { CompoundShape({}, "empty"); }).find("has no parts"), std::string::npos);
  EXPECT_NE(errorOf([] { twoCubes().sampleSurface(0.0); }).find("must be positive"), std::string::npos);
}
