// PrescribedMotionCalculus.hpp: the slope and the exact integral of a prescribed table.
#include "solids/PrescribedMotionCalculus.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace gcsph::solids;
using Eigen::Vector3d;

namespace {
PrescribedMotion table()
{
  PrescribedMotion m;
  m.times = {0.0, 1.0, 3.0};
  m.velocity = {Vector3d(0, 0, 0), Vector3d(2, 0, 0), Vector3d(2, 4, 0)};
  m.angularVelocity = {Vector3d(0, 0, 1), Vector3d(0, 0, 3), Vector3d(0, 0, 3)};
  return m;
}
}  // namespace

TEST(PrescribedMotionCalculus, SlopeIsRightContinuousAndZeroOutsideTheTable)
{
  const PrescribedMotion m = table();
  EXPECT_EQ(prescribedRateAt(m, -1.0, "b").velocity, Vector3d::Zero());
  EXPECT_EQ(prescribedRateAt(m, 0.0, "b").velocity, Vector3d(2, 0, 0));
  EXPECT_EQ(prescribedRateAt(m, 0.5, "b").angularVelocity, Vector3d(0, 0, 2));
  EXPECT_EQ(prescribedRateAt(m, 1.0, "b").velocity, Vector3d(0, 2, 0));  // the interval [1, 3)
  EXPECT_EQ(prescribedRateAt(m, 2.9, "b").angularVelocity, Vector3d::Zero());
  EXPECT_EQ(prescribedRateAt(m, 3.0, "b").velocity, Vector3d::Zero());
  EXPECT_EQ(prescribedRateAt(PrescribedMotion{{0.5}, {Vector3d(1, 1, 1)}, {Vector3d(2, 2, 2)}}, 0.5, "b").velocity,
            Vector3d::Zero());
}

TEST(PrescribedMotionCalculus, IntegralIsExactAcrossRowsAndEnds)
{
  const PrescribedMotion m = table();
  // v_x: 2t on [0,1], 2 after; v_y: 2(t-1) on [1,3], 4 after. int from -1 to 4:
  const PrescribedVelocity i = prescribedIntegral(m, -1.0, 4.0, "b");
  EXPECT_NEAR(i.velocity.x(), 1.0 + 2.0 * 3.0, 1e-14);
  EXPECT_NEAR(i.velocity.y(), 4.0 + 4.0, 1e-14);
  EXPECT_NEAR(i.angularVelocity.z(), 1.0 + 2.0 + 6.0 + 3.0, 1e-14);
  // Inside one interval, and an empty interval.
  EXPECT_NEAR(prescribedIntegral(m, 0.25, 0.75, "b").velocity.x(), 0.75 * 0.75 - 0.25 * 0.25, 1e-15);
  EXPECT_EQ(prescribedIntegral(m, 2.0, 2.0, "b").velocity, Vector3d::Zero());
  // Additive over a split at a row and off a row.
  for (const double s : {1.0, 1.7}) {
    const Vector3d a = prescribedIntegral(m, 0.3, s, "b").velocity + prescribedIntegral(m, s, 3.4, "b").velocity;
    EXPECT_TRUE(a.isApprox(prescribedIntegral(m, 0.3, 3.4, "b").velocity, 1e-15));
  }
}

TEST(PrescribedMotionCalculus, RejectsBadTablesAndIntervalsNamingTheBody)
{
  EXPECT_THROW(prescribedRateAt(PrescribedMotion{}, 0.0, "b"), gcsph::core::Error);
  EXPECT_THROW(prescribedIntegral(PrescribedMotion{}, 0.0, 1.0, "b"), gcsph::core::Error);
  try {
    prescribedIntegral(table(), 1.0, 0.5, "paddle");
    FAIL() << "accepted t1 < t0";
  } catch (const gcsph::core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'paddle'"), std::string::npos) << e.what();
  }
}
