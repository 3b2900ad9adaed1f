// The time step (24).
#include "core/Error.hpp"
#include "sph/TimeStepControl.hpp"

#include <gtest/gtest.h>

using gcsph::sph::timeStep;

TEST(TimeStep, AcousticLimit)
{
  // s min(delta/(cs + u), delta^2/nu) = 0.1 min(0.01/11, 1e-4/0.01) = 0.1 * 0.01/11.
  EXPECT_DOUBLE_EQ(timeStep({0.01, 10, 0.01, 0.1, 1}), 0.1 * 0.01 / 11);
  // The cavity tutorial at delta0 = 0.05: 0.1 * 0.05 / 11.
  EXPECT_DOUBLE_EQ(timeStep({0.05, 10, 0.01, 0.1, 1}), 0.1 * 0.05 / 11);
}

TEST(TimeStep, ViscousLimit)
{
  // delta^2/nu = 1e-4 / 1 < delta/(cs+u) = 9.09e-4.
  EXPECT_DOUBLE_EQ(timeStep({0.01, 10, 1, 0.2, 1}), 0.2 * 1e-4);
  // nu = 0: no viscous limit.
  EXPECT_DOUBLE_EQ(timeStep({0.01, 10, 0, 0.2, 0}), 0.2 * 0.01 / 10);
}

TEST(TimeStep, RejectsBadInput)
{
  EXPECT_THROW(timeStep({0, 10, 0.01, 0.1, 1}), gcsph::core::Error);
  EXPECT_THROW(timeStep({0.01, 0, 0.01, 0.1, 1}), gcsph::core::Error);
  EXPECT_THROW(timeStep({0.01, 10, -1, 0.1, 1}), gcsph::core::Error);
  EXPECT_THROW(timeStep({0.01, 10, 0.01, 1.5, 1}), gcsph::core::Error);
  EXPECT_THROW(timeStep({0.01, 10, 0.01, 0.1, -1}), gcsph::core::Error);
  try {
    timeStep({0.01, 10, 0.01, 0, 1});
    FAIL() << "no error";
  } catch (const gcsph::core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("courantFactor"), std::string::npos) << e.what();
  }
}
