#include "core/Banner.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <regex>
#include <string>

namespace gcsph::core {
namespace {

TEST(Banner, VersionAndRevisionComeFromTheBuild)
{
  EXPECT_FALSE(gcsphVersion().empty());
  EXPECT_TRUE(std::regex_match(std::string(gcsphVersion()), std::regex(R"(\d+\.\d+\.\d+)"))) << gcsphVersion();
  EXPECT_FALSE(gcsphGitRevision().empty());
}

TEST(Banner, TextHasEveryLine)
{
  Banner b;
  b.application = "gcsphSolve";
  b.casePath = "/cases/cavity";
  b.backend = "cuda: NVIDIA H100 (sm_90, 132 SMs, 81559 MiB)";
  b.threads = 4;
  b.dateTime = "2025-01-31 14:05:09";
  b.host = "node7";
  const std::string s = b.str();
  for (const std::string& line :
       {std::string("  Application : gcsphSolve\n"),
        "  Version     : " + std::string(gcsphVersion()) + " (git " + std::string(gcsphGitRevision()) + ")\n",
        std::string("  Date        : 2025-01-31 14:05:09\n"), std::string("  Host        : node7\n"),
        std::string("  Case        : /cases/cavity\n"),
        std::string("  Back-end    : cuda: NVIDIA H100 (sm_90, 132 SMs, 81559 MiB)\n"),
        std::string("  Threads     : 4 OpenMP\n")})
    EXPECT_NE(s.find(line), std::string::npos) << "missing '" << line << "' in\n" << s;
  EXPECT_EQ(s.back(), '\n');
}

TEST(Banner, NoBackEndLineForToolsWithoutKernels)
{
  Banner b;
  b.application = "gcsphDictionary";
  EXPECT_EQ(b.str().find("Back-end"), std::string::npos);
}

TEST(Banner, CollectFillsTheMachineFacts)
{
  const Banner b = Banner::collect("gcsphTest", ".", "cpu: test CPU");
  EXPECT_EQ(b.application, "gcsphTest");
  EXPECT_TRUE(b.casePath.is_absolute()) << b.casePath;
  EXPECT_EQ(b.threads, omp_get_max_threads());
  EXPECT_TRUE(std::regex_match(b.dateTime, std::regex(R"(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d)"))) << b.dateTime;
  EXPECT_FALSE(b.host.empty());
  EXPECT_EQ(b.backend, "cpu: test CPU");
  // "." normalises to the current directory, with no trailing "/." or "/".
  EXPECT_NE(b.str().find("  Case        : " + std::filesystem::current_path().string() + "\n"), std::string::npos)
      << b.str();
}

}  // namespace
}  // namespace gcsph::core
