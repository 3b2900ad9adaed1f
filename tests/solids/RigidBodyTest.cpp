// RigidBody.hpp: the prescribed-motion table and the motion names.
#include "solids/RigidBody.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace gcsph::solids;

TEST(PrescribedMotion, InterpolatesLinearlyAndHoldsBeyondTheEnds)
{
  PrescribedMotion m;
  m.times = {0.0, 1.0, 3.0};
  m.velocity = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 2, 0)};
  m.angularVelocity = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 3), Eigen::Vector3d(0, 0, 3)};
  EXPECT_TRUE(prescribedAt(m, -1.0, "b").velocity.isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(prescribedAt(m, 0.25, "b").velocity.isApprox(Eigen::Vector3d(0.25, 0, 0)));
  EXPECT_TRUE(prescribedAt(m, 0.5, "b").angularVelocity.isApprox(Eigen::Vector3d(0, 0, 2)));
  EXPECT_TRUE(prescribedAt(m, 2.0, "b").velocity.isApprox(Eigen::Vector3d(1, 1, 0)));
  EXPECT_TRUE(prescribedAt(m, 9.0, "b").velocity.isApprox(Eigen::Vector3d(1, 2, 0)));
}

TEST(PrescribedMotion, OneRowIsAConstant)
{
  PrescribedMotion m{{0.5}, {Eigen::Vector3d(1, 2, 3)}, {Eigen::Vector3d(4, 5, 6)}};
  for (const double t : {0.0, 0.5, 7.0}) {
    EXPECT_EQ(prescribedAt(m, t, "b").velocity, Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(prescribedAt(m, t, "b").angularVelocity, Eigen::Vector3d(4, 5, 6));
  }
}

TEST(PrescribedMotion, RejectsBadTablesNamingTheBody)
{
  PrescribedMotion empty;
  EXPECT_THROW(prescribedAt(empty, 0.0, "b"), gcsph::core::Error);
  PrescribedMotion unsorted{{0.0, 0.0}, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()},
                            {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}};
  try {
    prescribedAt(unsorted, 0.0, "stirrer");
    FAIL() << "accepted times that do not increase";
  } catch (const gcsph::core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'stirrer'"), std::string::npos) << e.what();
  }
  PrescribedMotion ragged{{0.0, 1.0}, {Eigen::Vector3d::Zero()}, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}};
  EXPECT_THROW(prescribedAt(ragged, 0.0, "b"), gcsph::core::Error);
}

TEST(BodyMotionName, RoundTripsAndRejectsUnknownNames)
{
  for (const BodyMotion m : {BodyMotion::free, BodyMotion::fixed, BodyMotion::prescribed})
    EXPECT_EQ(motionFromName(motionName(m)), m);
  EXPECT_THROW(motionFromName("floating"), gcsph::core::Error);
}
