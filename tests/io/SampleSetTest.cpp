// io/SampleSet.hpp: lines, point and particle sets of a sampleDict, and its bad input messages.
#include "core/Dictionary.hpp"
#include "io/SampleSet.hpp"

#include <gtest/gtest.h>

namespace gcsph::test {
namespace {

TEST(SampleSet, LinesAndPoints)
{
  const auto d = core::Dictionary::parse(
      "lines { l { start (0 0 0); end (0 2 0); nPoints 5; fields (U p); } }\n"
      "points { q { points ((0 0 0) (3 4 0) (3 4 1)); fields (p); } }\n",
      "sampleDict");
  const auto sets = io::readSampleSets(d);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].name, "l");
  ASSERT_EQ(sets[0].points.size(), 5u);
  EXPECT_EQ(sets[0].points[4][1], 2.0);
  EXPECT_EQ(sets[0].points[1][1], 0.5);
  EXPECT_EQ(sets[0].distance[3], 1.5);
  EXPECT_EQ(sets[0].fields, (std::vector<std::string>{"U", "p"}));
  EXPECT_EQ(sets[1].type, io::SampleSet::Type::points);
  EXPECT_EQ(sets[1].distance, (std::vector<double>{0, 5, 6}));
}

TEST(SampleSet, ParticleBox)
{
  const auto d = core::Dictionary::parse(
      "particles { slab { min (0 0 0.4); max (1 2 0.6); fields (U); } }\n", "sampleDict");
  const auto sets = io::readSampleSets(d);
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(sets[0].type, io::SampleSet::Type::particles);
  EXPECT_EQ(sets[0].min, (core::Vector{0, 0, 0.4}));
  EXPECT_EQ(sets[0].max, (core::Vector{1, 2, 0.6}));
  EXPECT_TRUE(sets[0].points.empty());
  EXPECT_EQ(sets[0].fields, (std::vector<std::string>{"U"}));
}

void expectError(const std::string& text, const std::string& fragment, int line)
{
  try {
    io::readSampleSets(core::Dictionary::parse(text, "sampleDict"));
    ADD_FAILURE() << "no error for: " << text;
  } catch (const core::FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
  }
}

TEST(SampleSet, BadInputMessages)
{
  expectError("lines { l { start (0 0 0); end (0 1 0); nPoints 1; fields (U); } }", "nPoints >= 2, found 1", 1);
  expectError("lines { l { start (0 0 0);\n end (0 0 0); nPoints 3; fields (U); } }", "start and end are the same", 2);
  expectError("lines { l { start (0 0 0); end (0 1 0); nPoint 3; fields (U); } }", "did you mean 'nPoints'", 1);
  expectError("lines { l { start (0 0 0); end (0 1 0); nPoints 3; fields (); } }", "the field list is empty", 1);
  expectError("lines { l { start (0 0 0); end (0 1 0); nPoints 3; fields (U U); } }", "'U' is listed twice", 1);
  expectError("lines { l { start (0 0 0); end (0 1 0); nPoints 3; fields (U); } }\n"
              "points { l { points ((0 0 0)); fields (p); } }",
              "name 'l' is used twice", 2);
  expectError("points { q { points (); fields (p); } }", "the point list is empty", 1);
  expectError("probes { }", "unknown", 1);
  expectError("lines { }", "'lines', 'points' and 'particles' are empty", 0);
  expectError("particles { s { min (0 0 0);\n max (1 -1 1); fields (U); } }", "max < min in y", 2);
  expectError("particles { s { min (0 0 0); max (1 1 1); points ((0 0 0)); fields (U); } }", "unknown", 1);
  expectError("particles { s { min (0 0 0); fields (U); } }", "max", 1);
  expectError("lines { l { start (0 0 0); end (0 1 0); nPoints 3; fields (U); } }\n"
              "particles { l { min (0 0 0); max (1 1 1); fields (p); } }",
              "name 'l' is used twice", 2);
  expectError("lines { l 3; }", "is a dictionary", 1);
  expectError("lines { l { end (0 1 0); nPoints 3; fields (U); } }", "start", 1);
}

}  // namespace
}  // namespace gcsph::test
