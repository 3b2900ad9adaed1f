// OpenFOAM time names (TimeName.hpp): general format, no trailing zeros, numeric sort.
#include "core/TimeName.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace gcsph::core {
namespace {

TEST(TimeName, WritesOpenFoamGeneralFormat)
{
  EXPECT_EQ(timeName(0), "0");
  EXPECT_EQ(timeName(0.1), "0.1");
  EXPECT_EQ(timeName(1e-5), "1e-05");
  EXPECT_EQ(timeName(2.5), "2.5");
  EXPECT_EQ(timeName(10), "10");
  EXPECT_EQ(timeName(1.0 / 3.0), "0.333333");
  EXPECT_EQ(timeName(0.1 + 0.2), "0.3"); // 0.30000000000000004: round-off never shows
  EXPECT_EQ(timeName(100000), "100000");
  EXPECT_EQ(timeName(1e6), "1e+06");
  EXPECT_EQ(timeName(1234567), "1.23457e+06");
  EXPECT_EQ(timeName(0.0001), "0.0001");
  EXPECT_EQ(timeName(-0.0), "0");
  EXPECT_EQ(timeName(-1.5), "-1.5");
  EXPECT_EQ(timeName(1.0 / 3.0, 8), "0.33333333");
  EXPECT_EQ(timeName(0.123456789, 3), "0.123");
}

TEST(TimeName, RejectsNonFiniteTimesAndBadPrecision)
{
  EXPECT_THROW(timeName(std::nan("")), Error);
  EXPECT_THROW(timeName(INFINITY), Error);
  EXPECT_THROW(timeName(1, 0), Error);
  EXPECT_THROW(timeName(1, 18), Error);
  try {
    timeName(1, 0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "timeName: timePrecision 0 is out of range; use 1 to 17 significant digits (OpenFOAM's default is 6)");
  }
}

TEST(TimeName, ParsesFolderNames)
{
  EXPECT_EQ(parseTimeName("0"), 0.0);
  EXPECT_EQ(parseTimeName("0.1"), 0.1);
  EXPECT_EQ(parseTimeName("1e-05"), 1e-5);
  EXPECT_EQ(parseTimeName("1e+06"), 1e6);
  EXPECT_EQ(parseTimeName("-1"), -1.0);
  EXPECT_EQ(parseTimeName("2.5"), 2.5);
}

TEST(TimeName, OnlyNumbersAreTimeFolders)
{
  for (const char* name : {"0.orig", "constant", "system", "", ".5", ".0.5.tmp-12", ".0.5.old-12", "inf", "nan", "-inf",
                           "1e", "+1", "1 ", " 1", "0x10", "1.5.2", "postProcessing", "VTK", "1e999"}) {
    EXPECT_FALSE(isTimeName(name)) << "'" << name << "'";
    EXPECT_FALSE(parseTimeName(name).has_value()) << "'" << name << "'";
  }
  for (const char* name : {"0", "0.5", "1e-05", "100", "-0.5"})
    EXPECT_TRUE(isTimeName(name)) << name;
}

TEST(TimeName, NameAndParseRoundTrip)
{
  for (double t = 0; t < 3; t += 0.0137) {
    const std::string name = timeName(t);
    const auto back = parseTimeName(name);
    ASSERT_TRUE(back.has_value()) << name;
    EXPECT_EQ(timeName(*back), name);
    EXPECT_NEAR(*back, t, 1e-6 * std::max(1.0, t));
  }
}

TEST(TimeName, SortsNumericallyNotAlphabetically)
{
  std::vector<std::string> names{"10", "2", "0.5", "1e-05", "0", "100", "-1"};
  sortTimeNames(names);
  EXPECT_EQ(names, (std::vector<std::string>{"-1", "0", "1e-05", "0.5", "2", "10", "100"}));

  std::vector<std::string> bad{"1", "constant"};
  try {
    sortTimeNames(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "sortTimeNames: 'constant' is not a time name (a number such as 0, 0.5 or 1e-05)");
  }
}

} // namespace
} // namespace gcsph::core
