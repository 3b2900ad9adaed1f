// The support factor the pre-processing reads from system/sphSchemes (geometry/
// SupportRadius.hpp): the file's value, the solver's default 3 without the file or the
// key, and a non-positive value refused naming the file and line.
#include "geometry/SupportRadius.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace gcsph;

namespace {

struct TempCase {
  std::filesystem::path root;
  TempCase()
  {
    root = std::filesystem::temp_directory_path() /
           ("gcsphSupportRadius-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root / "system");
    std::filesystem::create_directories(root / "constant");
  }
  ~TempCase() { std::filesystem::remove_all(root); }
  void schemes(const std::string& text) const { std::ofstream(root / "system" / "sphSchemes") << text; }
};

} // namespace

TEST(SupportRadius, TheCasesValueOrTheSolversDefault)
{
  const TempCase c;
  EXPECT_EQ(geometry::readSupportFactor(core::CaseDirectory(c.root)), 3.0) << "no sphSchemes";
  c.schemes("kernel quintic;\n");
  EXPECT_EQ(geometry::readSupportFactor(core::CaseDirectory(c.root)), 3.0) << "no support key";
  c.schemes("kernel quintic;\nsupport 2.4;\n");
  EXPECT_EQ(geometry::readSupportFactor(core::CaseDirectory(c.root)), 2.4);
}

TEST(SupportRadius, ANonPositiveSupportIsAnErrorAtItsLine)
{
  const TempCase c;
  c.schemes("kernel quintic;\nsupport -1;\n");
  try {
    geometry::readSupportFactor(core::CaseDirectory(c.root));
    FAIL() << "no error";
  } catch (const core::FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find("support must be positive"), std::string::npos) << e.what();
    EXPECT_NE(e.where().file.find("sphSchemes"), std::string::npos) << e.where().file;
    EXPECT_EQ(e.where().line, 2);
  }
  c.schemes("support three;\n");
  EXPECT_THROW(geometry::readSupportFactor(core::CaseDirectory(c.root)), core::FatalIOError) << "not a number";
}
