// combine: the parallel axis theorem, checked on two unit cubes that make a 2 x 1 x 1 box.
#include "geometry/MassProperties.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace gcsph;
using namespace gcsph::geometry;

namespace {

MassProperties unitCube(const Eigen::Vector3d& centre)
{
  MassProperties m;
  m.volume = 1.0;
  m.centre = centre;
  m.inertia = Eigen::Matrix3d::Identity() / 6.0;
  return m;
}

}  // namespace

TEST(MassProperties, TwoCubesMakeABox)
{
  const MassProperties m = combine({unitCube({0.5, 0.5, 0.5}), unitCube({1.5, 0.5, 0.5})});
  EXPECT_DOUBLE_EQ(m.volume, 2.0);
  EXPECT_NEAR((m.centre - Eigen::Vector3d(1.0, 0.5, 0.5)).norm(), 0.0, 1e-15);
  // Box 2 x 1 x 1: V/12 (b^2 + c^2, a^2 + c^2, a^2 + b^2).
  const Eigen::Matrix3d expected = Eigen::Vector3d(2.0 / 12 * 2, 2.0 / 12 * 5, 2.0 / 12 * 5).asDiagonal();
  EXPECT_NEAR((m.inertia - expected).norm(), 0.0, 1e-15);
}

TEST(MassProperties, NothingToCombineIsAnError)
{
  EXPECT_THROW(combine({}), core::Error);
}
