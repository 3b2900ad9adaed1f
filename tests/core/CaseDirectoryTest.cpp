// Case directory (CaseDirectory.hpp): layout checks, time listing, -time selection,
// cleaning of stale temporaries.
#include "core/CaseDirectory.hpp"

#include "ScratchFolder.hpp"
#include "core/Error.hpp"
#include "core/TimeFolderWriter.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

namespace gcsph::core {
namespace {

namespace fs = std::filesystem;
using test::ScratchFolder;

std::vector<std::string> names(const std::vector<CaseDirectory::Time>& times)
{
  std::vector<std::string> n;
  for (const auto& t : times)
    n.push_back(t.name);
  return n;
}

std::string errorOf(const auto& f)
{
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CaseDirectory, NamesWhatIsMissing)
{
  ScratchFolder scratch;
  const std::string root = scratch.path().string();
  EXPECT_EQ(errorOf([&] { CaseDirectory c(scratch.path()); }),
            "'" + root +
                "' is not a case directory: system/ and constant/ missing (a case has system/ and constant/; copy a "
                "tutorial to start one)");
  fs::create_directory(scratch.path() / "system");
  EXPECT_EQ(errorOf([&] { CaseDirectory c(scratch.path()); }),
            "'" + root +
                "' is not a case directory: constant/ missing (a case has system/ and constant/; copy a tutorial to "
                "start one)");
  EXPECT_EQ(errorOf([&] { CaseDirectory c(scratch.path() / "nowhere"); }),
            "case directory '" + root + "/nowhere' does not exist or is not a folder; give the case with -case DIR");
  fs::create_directory(scratch.path() / "constant");
  EXPECT_NO_THROW(CaseDirectory c(scratch.path()));
}

TEST(CaseDirectory, Paths)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  EXPECT_EQ(c.root(), scratch.path());
  EXPECT_EQ(c.systemPath("controlDict"), scratch.path() / "system" / "controlDict");
  EXPECT_EQ(c.systemPath(), scratch.path() / "system");
  EXPECT_EQ(c.constantPath("triSurface/body.stl"), scratch.path() / "constant" / "triSurface" / "body.stl");
  EXPECT_EQ(c.timePath("0.5"), scratch.path() / "0.5");
  EXPECT_EQ(c.timePath(1e-5, 6), scratch.path() / "1e-05");
}

// A case with time folders 0 0.1 0.5 1 2 10 and things that are not times.
void makeTimes(const fs::path& root)
{
  for (const char* t : {"10", "0", "0.5", "2", "0.1", "1", "0.orig", "postProcessing", ".0.7.tmp-123", ".3.old-99"}) {
    fs::create_directory(root / t);
  }
  test::writeText(root / "5", "a file named like a time is not a time folder");
}

TEST(CaseDirectory, ListsTimeFoldersNumerically)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  EXPECT_TRUE(c.times().empty());
  EXPECT_EQ(errorOf([&] { c.latestTime(); }),
            "case '" + c.root().string() + "' has no time folders (run the pre-processing to write 0/)");
  EXPECT_THROW(c.startTime(), Error);

  makeTimes(c.root());
  EXPECT_EQ(names(c.times()), (std::vector<std::string>{"0", "0.1", "0.5", "1", "2", "10"}));
  EXPECT_EQ(c.latestTime().name, "10");
  EXPECT_EQ(c.latestTime().value, 10.0);
  EXPECT_EQ(c.startTime().name, "0");
}

TEST(CaseDirectory, TwoFoldersOfOneTimeAreAnError)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  fs::create_directory(c.root() / "0.1");
  fs::create_directory(c.root() / "0.10");
  EXPECT_EQ(errorOf([&] { c.times(); }),
            "case '" + c.root().string() +
                "': time folders '0.1' and '0.10' both name time 0.1; remove or rename one of them");
}

TEST(CaseDirectory, SelectsTimesWithOpenFoamSyntax)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  makeTimes(c.root());
  using V = std::vector<std::string>;
  EXPECT_EQ(names(c.selectTimes("0.5")), (V{"0.5"}));
  EXPECT_EQ(names(c.selectTimes("0:1")), (V{"0", "0.1", "0.5", "1"}));
  EXPECT_EQ(names(c.selectTimes(":1")), (V{"0", "0.1", "0.5", "1"}));
  EXPECT_EQ(names(c.selectTimes("1:")), (V{"1", "2", "10"}));
  EXPECT_EQ(names(c.selectTimes(":")), (V{"0", "0.1", "0.5", "1", "2", "10"}));
  EXPECT_EQ(names(c.selectTimes("0.1,0.5:1")), (V{"0.1", "0.5", "1"}));
  EXPECT_EQ(names(c.selectTimes("10, 0.5 ,0:0.5")), (V{"0", "0.1", "0.5", "10"})); // each once, sorted
  EXPECT_EQ(names(c.selectTimes("0.3:0.7")), (V{"0.5"}));
  // Tolerance: a time typed with round-off still matches, and range ends are widened.
  EXPECT_EQ(names(c.selectTimes("0.50000000001")), (V{"0.5"}));
  EXPECT_EQ(names(c.selectTimes("0.10000000001:0.49999999999")), (V{"0.1", "0.5"}));
  EXPECT_EQ(names(c.selectTimes("0.50001", 1e-4)), (V{"0.5"}));
}

TEST(CaseDirectory, TimeSelectionErrors)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  makeTimes(c.root());
  const std::string hint = "; use a time (0.5), a range (0:1, :1, 1:) or a comma-separated list of them (0.1,0.5:1)";
  EXPECT_EQ(errorOf([&] { c.selectTimes("0.50001"); }), "-time '0.50001' selects no time folder of case '" +
                                                            c.root().string() +
                                                            "'; the case has times 0, 0.1, 0.5, 1, 2, 10");
  EXPECT_EQ(errorOf([&] { c.selectTimes("3:9"); }), "-time '3:9' selects no time folder of case '" + c.root().string() +
                                                        "'; the case has times 0, 0.1, 0.5, 1, 2, 10");
  EXPECT_EQ(errorOf([&] { c.selectTimes("abc"); }), "-time 'abc': 'abc' is not a number" + hint);
  EXPECT_EQ(errorOf([&] { c.selectTimes("1:2:3"); }), "-time '1:2:3': '1:2:3' has two ':'" + hint);
  EXPECT_EQ(errorOf([&] { c.selectTimes(""); }), "-time '': empty item" + hint);
  EXPECT_EQ(errorOf([&] { c.selectTimes("0.1,"); }), "-time '0.1,': empty item" + hint);
  EXPECT_EQ(errorOf([&] { c.selectTimes("2:1"); }),
            "-time '2:1': range '2:1' is empty (its start is after its end)" + hint);
  EXPECT_EQ(errorOf([&] { c.selectTimes("0:x"); }), "-time '0:x': 'x' is not a number" + hint);
}

TEST(CaseDirectory, ListingOfManyTimesIsShortened)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  for (int i = 0; i < 20; ++i)
    fs::create_directory(c.root() / std::to_string(i));
  EXPECT_EQ(errorOf([&] { c.selectTimes("100"); }), "-time '100' selects no time folder of case '" + c.root().string() +
                                                        "'; the case has times 0, 1, 2, 3, ..., 16, 17, 18, 19");
}

TEST(CaseDirectory, RemovesStaleTemporariesAndRestoresDisplacedTimes)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  const long dead = test::deadPid();
  const long self = static_cast<long>(::getpid());
  const long running = static_cast<long>(::getppid()); // alive and not this process
  const auto hidden = [&](const std::string& name) { return c.root() / name; };

  fs::create_directory(c.root() / "0");
  fs::create_directories(hidden(TimeFolderWriter::temporaryName("0.7", dead)) / "lagrangian");
  fs::create_directory(hidden(TimeFolderWriter::temporaryName("0.8", self)));
  fs::create_directory(hidden(TimeFolderWriter::temporaryName("0.9", running)));
  // 0.5 was replaced (new one in place, old one left): the old one goes.
  fs::create_directory(c.root() / "0.5");
  test::writeText(c.root() / "0.5" / "new", "new");
  fs::create_directory(hidden(TimeFolderWriter::displacedName("0.5", dead)));
  // 0.3's writer died between the renames: the old one is the only complete 0.3.
  fs::create_directory(hidden(TimeFolderWriter::displacedName("0.3", dead)));
  test::writeText(hidden(TimeFolderWriter::displacedName("0.3", dead)) / "old", "old");
  fs::create_directory(c.root() / ".hiddenButNotOurs");

  auto handled = c.removeStaleTemporaries();
  std::sort(handled.begin(), handled.end());
  std::vector<fs::path> expected{
      hidden(TimeFolderWriter::displacedName("0.3", dead)), hidden(TimeFolderWriter::displacedName("0.5", dead)),
      hidden(TimeFolderWriter::temporaryName("0.7", dead)), hidden(TimeFolderWriter::temporaryName("0.8", self))};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(handled, expected);
  EXPECT_EQ(names(c.times()), (std::vector<std::string>{"0", "0.3", "0.5"}));
  EXPECT_EQ(test::readText(c.root() / "0.3" / "old"), "old");
  EXPECT_EQ(test::readText(c.root() / "0.5" / "new"), "new");
  EXPECT_TRUE(fs::exists(hidden(TimeFolderWriter::temporaryName("0.9", running)))) << "a running writer's temporary";
  EXPECT_TRUE(fs::exists(c.root() / ".hiddenButNotOurs"));
  EXPECT_TRUE(c.removeStaleTemporaries().empty());
}

TEST(CaseDirectory, ParsesTemporaryNames)
{
  const auto t = TimeFolderWriter::parseTemporaryName(".1e-05.tmp-4242");
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->timeName, "1e-05");
  EXPECT_EQ(t->pid, 4242);
  EXPECT_FALSE(t->displaced);
  const auto d = TimeFolderWriter::parseTemporaryName(".0.5.old-7");
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->timeName, "0.5");
  EXPECT_TRUE(d->displaced);
  for (const char* name :
       {"0.5", ".0.5", ".0.5.tmp-", ".0.5.tmp-x", ".abc.tmp-12", ".tmp-12", ".0.5.tmp-12x", ".0.5.tmp-0"}) {
    EXPECT_FALSE(TimeFolderWriter::parseTemporaryName(name).has_value()) << name;
  }
}

} // namespace
} // namespace gcsph::core
