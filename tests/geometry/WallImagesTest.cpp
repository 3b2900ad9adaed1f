// The wall layer's mirror images beyond the symmetry faces (geometry/WallImages.hpp): none
// without a symmetry face; in a slab thinner than the reach (the quick cavity's, 2 delta0
// between symmetry z faces, R = 3 delta0) exactly the brute-force images z' = 2kT +- z of
// each wall site within R of the box (images of images included), each with the site's
// normal and velocity reflected, area 0, kind wall, none inside the box and none doubled; a
// corner of two symmetry faces gets the images across each and across both (within R of
// the box only); a non-positive reach is an error.
#include "geometry/BoxLattice.hpp"
#include "geometry/WallImages.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace gcsph;
using namespace gcsph::geometry;

namespace {

BoxDomain box(Vec3d max, FaceCondition all)
{
  BoxDomain d;
  d.max = max;
  for (auto& f : d.faces) f.type = all;
  return d;
}

// Through the box's nearest point (y clamped into it).
double distanceToBox(const BoxDomain& d, const Vec3d& y)
{
  const Vec3d nearest{std::clamp(y.x, d.min.x, d.max.x), std::clamp(y.y, d.min.y, d.max.y),
                      std::clamp(y.z, d.min.z, d.max.z)};
  return norm(y - nearest);
}

bool inside(const BoxDomain& d, const Vec3d& y, double tol)
{
  for (int a = 0; a < 3; ++a)
    if (y[a] < d.min[a] - tol || y[a] > d.max[a] + tol) return false;
  return true;
}

}  // namespace

TEST(WallImages, NoneWithoutASymmetryFace)
{
  BoxDomain d = box({1, 1, 0.1}, FaceCondition::noSlip);
  d.faces[4].type = d.faces[5].type = FaceCondition::periodic;
  EXPECT_TRUE(wallImages(d, boundaryLayer(d, 0.05), 0.15).position.empty());
}

TEST(WallImages, ASlabThinnerThanTheReachGetsEveryImageOfAnImage)
{
  const double delta0 = 0.05, R = 3 * delta0, T = 0.1, tol = 1e-12;
  BoxDomain d = box({1, 1, T}, FaceCondition::noSlip);
  d.faces[3].type = FaceCondition::movingWall;  // the lid, along x
  d.faces[3].wallVelocity = Vec3d{1, 0, 0};
  d.faces[4].type = d.faces[5].type = FaceCondition::symmetry;
  const BoundaryLayer layer = boundaryLayer(d, delta0);
  const BoundaryLayer images = wallImages(d, layer, R);
  // Brute force: z' = 2 k T + s z for every wall site, off the site, within R of the box.
  std::vector<Vec3d> expected;
  std::vector<std::size_t> source;
  std::vector<bool> flipped;
  for (std::size_t i = 0; i < layer.position.size(); ++i) {
    if (layer.kind[i] != BoundarySiteKind::wall) continue;
    const Vec3d x = layer.position[i];
    for (int k = -3; k <= 3; ++k)
      for (int s : {1, -1}) {
        const Vec3d y{x.x, x.y, 2 * k * T + s * x.z};
        if (std::abs(y.z - x.z) < tol || !(distanceToBox(d, y) < R)) continue;
        if (std::any_of(expected.begin(), expected.end(), [&](const Vec3d& e) { return norm(e - y) < tol; })) continue;
        expected.push_back(y);
        source.push_back(i);
        flipped.push_back(s < 0);
      }
  }
  ASSERT_EQ(images.position.size(), expected.size());
  EXPECT_EQ(images.position.size(), 672u) << "336 wall sites: the two on the planes 1 image each, the two between 3";
  for (std::size_t e = 0; e < expected.size(); ++e) {
    std::size_t found = images.position.size();
    for (std::size_t j = 0; j < images.position.size(); ++j)
      if (norm(images.position[j] - expected[e]) < tol) {
        EXPECT_EQ(found, images.position.size()) << "an image doubled";
        found = j;
      }
    ASSERT_LT(found, images.position.size()) << "missing image " << expected[e].x << " " << expected[e].y << " "
                                             << expected[e].z;
    const Vec3d n = layer.normal[source[e]], u = layer.velocity[source[e]];
    const double sz = flipped[e] ? -1 : 1;
    EXPECT_EQ(images.normal[found], (Vec3d{n.x, n.y, sz * n.z}));
    EXPECT_EQ(images.velocity[found], (Vec3d{u.x, u.y, sz * u.z}));
    EXPECT_EQ(images.area[found], 0.0);
    EXPECT_EQ(images.kind[found], BoundarySiteKind::wall);
    EXPECT_FALSE(inside(d, images.position[found], 1e-9));
  }
  // The lid's images move with the lid.
  int lidImages = 0;
  for (std::size_t j = 0; j < images.position.size(); ++j)
    if (std::abs(images.position[j].y - 1) < tol && images.position[j].x > tol && images.position[j].x < 1 - tol) {
      EXPECT_EQ(images.velocity[j], (Vec3d{1, 0, 0}));
      ++lidImages;
    }
  EXPECT_GT(lidImages, 0);
}

TEST(WallImages, ACornerOfTwoSymmetryFacesGetsImagesAcrossEachAndBoth)
{
  const double delta0 = 0.1, R = 0.25, tol = 1e-12;
  BoxDomain d = box({1, 1, 1}, FaceCondition::noSlip);
  d.faces[1].type = FaceCondition::symmetry;  // xMax
  d.faces[4].type = FaceCondition::symmetry;  // zMin
  const BoundaryLayer layer = boundaryLayer(d, delta0);
  const BoundaryLayer images = wallImages(d, layer, R);
  // A floor site near the edge x = 1, z = 0: (0.95, 0, 0.05) has images across x = 1
  // (1.05), across z = 0 (-0.05) and across both; (0.75, 0, 0.25) none (0.25 from each).
  const auto count = [&](const Vec3d& y) {
    return std::count_if(images.position.begin(), images.position.end(),
                         [&](const Vec3d& p) { return norm(p - y) < tol; });
  };
  for (const Vec3d& y : {Vec3d{1.05, 0, 0.05}, Vec3d{0.95, 0, -0.05}, Vec3d{1.05, 0, -0.05}})
    EXPECT_EQ(count(y), 1) << y.x << " " << y.y << " " << y.z;
  EXPECT_EQ(count({1.25, 0, 0.25}), 0);
  EXPECT_EQ(count({0.75, 0, -0.25}), 0);
  // Across both only within R of the box: (0.85, 0, 0.15) -> (1.15, 0, -0.15) lies 0.21 off.
  EXPECT_EQ(count({1.15, 0, -0.15}), 1);
  EXPECT_EQ(count({1.25, 0, -0.15}), 0) << "a site 0.25 from x = 1 has no image across it";
  for (std::size_t j = 0; j < images.position.size(); ++j) {
    EXPECT_LT(distanceToBox(d, images.position[j]), R);
    EXPECT_FALSE(inside(d, images.position[j], 1e-9));
  }
  // A floor image across both: its normal is the floor's (+y), unchanged.
  for (std::size_t j = 0; j < images.position.size(); ++j)
    if (norm(images.position[j] - Vec3d{1.05, 0.05, -0.05}) < tol) {
      EXPECT_EQ(images.normal[j], (Vec3d{0, 1, 0}));
    }
}

TEST(WallImages, ANonPositiveReachIsAnError)
{
  BoxDomain d = box({1, 1, 1}, FaceCondition::noSlip);
  d.faces[4].type = FaceCondition::symmetry;
  const BoundaryLayer layer = boundaryLayer(d, 0.1);
  EXPECT_THROW(wallImages(d, layer, 0.0), core::Error);
  EXPECT_THROW(wallImages(d, layer, -1.0), core::Error);
}
