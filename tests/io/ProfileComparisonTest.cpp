// io/ProfileComparison.hpp: a sample equal to the reference gives 0, a shifted one the
// shift, linear interpolation between sample points, excludeEnds, and the errors.
#include "core/Error.hpp"
#include "io/ProfileComparison.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gcsph::test {
namespace {

const std::vector<std::array<double, 2>> reference{{1.0, 1.0}, {0.75, 0.2}, {0.5, -0.2}, {0.1, -0.06}, {0.0, 0.0}};

TEST(ProfileComparison, EqualSampleGivesZero)
{
  std::vector<double> x, f;
  for (const auto& [a, v] : reference) {
    x.push_back(a);
    f.push_back(v);
  }
  const auto c = io::compareProfile(x, f, reference, 1.0, false);
  EXPECT_EQ(c.maxDeviation, 0.0);
  EXPECT_EQ(c.meanDeviation, 0.0);
  EXPECT_EQ(c.deviation.size(), 5u);
}

TEST(ProfileComparison, ShiftedSampleGivesTheShiftOverScale)
{
  // A linear sample f = 2x - 1 on 11 points; reference points on f + 0.1 except the ends.
  std::vector<double> x, f;
  for (int k = 0; k <= 10; ++k) {
    x.push_back(k / 10.0);
    f.push_back(2 * x.back() - 1);
  }
  std::vector<std::array<double, 2>> ref{{0.0, 5.0}, {0.25, 2 * 0.25 - 1 + 0.1}, {0.63, 2 * 0.63 - 1 - 0.1}, {1.0, 5.0}};
  const auto c = io::compareProfile(x, f, ref, 2.0, true);
  EXPECT_EQ(c.excluded, 2u);
  ASSERT_EQ(c.deviation.size(), 2u);
  EXPECT_NEAR(c.maxDeviation, 0.05, 1e-14);
  EXPECT_NEAR(c.meanDeviation, 0.05, 1e-14);
  EXPECT_NEAR(c.sampled[1], 2 * 0.63 - 1, 1e-14);
  // Without excludeEnds the wall points count: |(-1) - 5| / 2 = 3.
  const auto all = io::compareProfile(x, f, ref, 2.0, false);
  EXPECT_NEAR(all.maxDeviation, 3.0, 1e-14);
  EXPECT_EQ(all.worstAbscissa, 0.0);
}

TEST(ProfileComparison, Errors)
{
  const std::vector<double> x{0, 0.5, 1}, f{0, 1, 2};
  EXPECT_THROW(io::compareProfile({0.5, 0.5}, {1, 2}, reference, 1, false), core::Error);
  EXPECT_THROW(io::compareProfile({0.5}, {1}, reference, 1, false), core::Error);
  EXPECT_THROW(io::compareProfile(x, f, {{1.5, 0}}, 1, false), core::Error);
  EXPECT_THROW(io::compareProfile(x, f, {{0.5, 0}}, 0, false), core::Error);
  EXPECT_THROW(io::compareProfile(x, {0, std::nan(""), 2}, {{0.25, 0}}, 1, false), core::Error);
  EXPECT_THROW(io::compareProfile(x, f, {{0, 0}, {1, 0}}, 1, true), core::Error);
  try {
    io::compareProfile(x, f, {{1.5, 0}}, 1, false);
  } catch (const core::Error& e) {
    EXPECT_STREQ(e.what(), "reference point at 1.5 lies outside the sampled range [0, 1] (no extrapolation)");
  }
}

}  // namespace
}  // namespace gcsph::test
