// io/ReferenceTable.hpp on the shipped Ghia et al. data and on defective files.
#include "core/Error.hpp"
#include "io/ReferenceTable.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace gcsph::test {
namespace {

TEST(ReferenceTable, ReadsGhia)
{
  const std::filesystem::path file = std::filesystem::path(GCSPH_SOURCE_DIR) / "etc/referenceData/ghia1982-re100.dat";
  const auto sections = io::readReferenceSections(file);
  ASSERT_EQ(sections.size(), 2u);
  EXPECT_EQ(sections[0].name, "u-vertical-centreline");
  EXPECT_EQ(sections[0].points.size(), 17u);  // Ghia et al. Table I: 17 points
  EXPECT_EQ(sections[0].points[8][0], 0.5);
  EXPECT_EQ(sections[0].points[8][1], -0.20581);
  EXPECT_EQ(io::readReferenceSection(file, "v-horizontal-centreline").points.size(), 17u);
  try {
    io::readReferenceSection(file, "u-centreline");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no section [u-centreline]; its sections are: u-vertical-centreline, "
                                         "v-horizontal-centreline"),
              std::string::npos)
        << e.what();
  }
}

TEST(ReferenceTable, DefectsNameTheLine)
{
  const auto file = std::filesystem::temp_directory_path() / ("gcsphRef-" + std::to_string(::getpid()) + ".dat");
  const auto expectLine = [&](const std::string& text, int line, const std::string& fragment) {
    std::ofstream(file) << text;
    try {
      io::readReferenceSections(file);
      ADD_FAILURE() << "no error for " << text;
    } catch (const core::FatalIOError& e) {
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectLine("# header\n0 1\n", 2, "data row before the first section");
  expectLine("[a]\n0 1\n0 x\n", 3, "expected two numbers");
  expectLine("[a]\n0 1 2\n", 2, "expected two numbers");
  expectLine("[a]\n[b]\n0 1\n", 1, "has no data rows");
  expectLine("[a]\n0 1\n[a]\n0 1\n", 3, "appears twice");
  std::filesystem::remove(file);
  EXPECT_THROW(io::readReferenceSections(file), core::FatalIOError);
}

}  // namespace
}  // namespace gcsph::test
