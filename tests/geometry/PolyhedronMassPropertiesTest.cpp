// The divergence-theorem mass properties on their own: the unit tetrahedron's textbook
// values and a non-convex solid (the formulas do not need convexity).
#include "geometry/PolyhedronMassProperties.hpp"

#include <gtest/gtest.h>

using namespace gcsph::geometry;

TEST(PolyhedronMassProperties, UnitTetrahedron)
{
  const std::vector<Eigen::Vector3d> v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::vector<int>> f{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const MassProperties m = polyhedronMassProperties(v, f);
  EXPECT_NEAR(m.volume, 1.0 / 6.0, 1e-15);
  EXPECT_NEAR((m.centre - Eigen::Vector3d::Constant(0.25)).norm(), 0.0, 1e-15);
  // About the centroid: diagonal 1/80, off-diagonal +1/480.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(m.inertia(i, j), i == j ? 1.0 / 80.0 : 1.0 / 480.0, 1e-15) << i << j;
}

TEST(PolyhedronMassProperties, CubeWithAValley)
{
  // The unit cube less the prism under the V from (0,*,1) down to (0.5,*,0.5) up to
  // (1,*,1): volume 3/4, centre z = (1/2 - 1/4 * 5/6) / (3/4) = 7/18.
  const std::vector<Eigen::Vector3d> v{{0, 0, 0}, {0.5, 0, 0},   {1, 0, 0}, {1, 1, 0}, {0.5, 1, 0},   {0, 1, 0},
                                       {0, 0, 1}, {0.5, 0, 0.5}, {1, 0, 1}, {1, 1, 1}, {0.5, 1, 0.5}, {0, 1, 1}};
  const std::vector<std::vector<int>> f{{0, 5, 4, 3, 2, 1}, {0, 1, 7, 6}, {1, 2, 8, 7},   {5, 11, 10, 4}, {4, 10, 9, 3},
                                        {0, 6, 11, 5},      {2, 3, 9, 8}, {6, 7, 10, 11}, {7, 8, 9, 10}};
  const MassProperties m = polyhedronMassProperties(v, f);
  EXPECT_NEAR(m.volume, 0.75, 1e-15);
  EXPECT_NEAR((m.centre - Eigen::Vector3d(0.5, 0.5, 7.0 / 18.0)).norm(), 0.0, 1e-15);
}
