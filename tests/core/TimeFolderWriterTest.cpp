// Atomic time folders (TimeFolderWriter.hpp): nothing is visible before commit(), a
// replaced time is swapped in whole, and a writer killed mid-write leaves the earlier
// times untouched and no half-written <time>.
#include "core/TimeFolderWriter.hpp"

#include "ScratchFolder.hpp"
#include "core/CaseDirectory.hpp"
#include "core/Error.hpp"
#include "core/FieldIO.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <gtest/gtest.h>
#include <map>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace gcsph::core {
namespace {

namespace fs = std::filesystem;
using test::ScratchFolder;

// Every file below `root`, relative path -> bytes: to compare whole trees byte by byte.
std::map<std::string, std::string> snapshot(const fs::path& root)
{
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file())
      files[fs::relative(e.path(), root).string()] = test::readText(e.path());
  }
  return files;
}

std::vector<std::string> hiddenEntries(const fs::path& root)
{
  std::vector<std::string> hidden;
  for (const auto& e : fs::directory_iterator(root)) {
    const auto name = e.path().filename().string();
    if (name.front() == '.')
      hidden.push_back(name);
  }
  return hidden;
}

std::vector<double> ramp(std::size_t n, double offset)
{
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i)
    v[i] = offset + 0.001 * static_cast<double>(i);
  return v;
}

void writeTime(const CaseDirectory& c, double t, double offset)
{
  TimeFolderWriter w(c, t);
  const auto values = ramp(1000, offset);
  writeScalarField(w.cloudPath("fluid") / "p", values, WriteFormat::ascii, w.cloudLocation("fluid"));
  writeScalarField(w.cloudPath("fluid") / "rho", values, WriteFormat::binary, w.cloudLocation("fluid"));
  w.commit();
}

TEST(TimeFolderWriter, NothingIsVisibleBeforeCommit)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  TimeFolderWriter w(c, 0.5);
  EXPECT_EQ(w.timeName(), "0.5");
  EXPECT_EQ(w.finalPath(), c.root() / "0.5");
  EXPECT_EQ(w.path(), c.root() / TimeFolderWriter::temporaryName("0.5", static_cast<long>(::getpid())));
  EXPECT_EQ(w.cloudLocation("fluid"), "0.5/lagrangian/fluid");
  const fs::path cloud = w.cloudPath("fluid");
  EXPECT_EQ(cloud, w.path() / "lagrangian" / "fluid");
  EXPECT_TRUE(fs::is_directory(cloud));
  writeScalarField(cloud / "p", ramp(10, 0), WriteFormat::ascii, w.cloudLocation("fluid"));
  EXPECT_TRUE(c.times().empty()) << "the temporary is not a time";
  EXPECT_FALSE(fs::exists(w.finalPath()));
  w.commit();
  EXPECT_TRUE(w.committed());
  EXPECT_FALSE(fs::exists(w.path()));
  ASSERT_EQ(c.times().size(), 1u);
  EXPECT_EQ(c.latestTime().name, "0.5");
  EXPECT_EQ(readScalarField(c.root() / "0.5" / "lagrangian" / "fluid" / "p"), ramp(10, 0));
  EXPECT_THROW(w.commit(), Error);
  EXPECT_TRUE(hiddenEntries(c.root()).empty());
}

TEST(TimeFolderWriter, DestroyedWithoutCommitLeavesNothing)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  {
    TimeFolderWriter w(c, 1e-5);
    writeScalarField(w.cloudPath("fluid") / "p", ramp(10, 0), WriteFormat::binary);
    EXPECT_TRUE(fs::exists(w.path()));
  }
  EXPECT_FALSE(fs::exists(c.root() / "1e-05"));
  EXPECT_TRUE(hiddenEntries(c.root()).empty());
}

TEST(TimeFolderWriter, ReplacesAnExistingTimeWhole)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  writeTime(c, 0.1, 1.0);
  test::writeText(c.root() / "0.1" / "onlyInOld", "x");
  writeTime(c, 0.1, 2.0);
  EXPECT_FALSE(fs::exists(c.root() / "0.1" / "onlyInOld")) << "the new time replaces the old, it does not merge";
  EXPECT_EQ(readScalarField(c.root() / "0.1" / "lagrangian" / "fluid" / "p"), ramp(1000, 2.0));
  EXPECT_TRUE(hiddenEntries(c.root()).empty());
}

TEST(TimeFolderWriter, RejectsBadTimeNames)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  try {
    TimeFolderWriter w(c, std::string("constant"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cannot write time folder 'constant': not a time name (a number such as 0, 0.5 or 1e-05)");
  }
  EXPECT_THROW(TimeFolderWriter(c, std::nan("")), Error);
}

TEST(TimeFolderWriter, ReusesAStaleTemporaryOfItsOwnPid)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  const fs::path stale = c.root() / TimeFolderWriter::temporaryName("0.2", static_cast<long>(::getpid()));
  test::writeText(stale / "leftover", "from a crashed run with the same pid");
  TimeFolderWriter w(c, 0.2);
  EXPECT_FALSE(fs::exists(stale / "leftover"));
  w.commit();
  EXPECT_TRUE(fs::is_empty(c.root() / "0.2"));
}

// Forks a writer of time `t` that writes many large fields slowly, waits until it is in
// the middle of writing, and SIGKILLs it. Returns the child's pid.
long killWriterMidWay(const CaseDirectory& c, double t)
{
  int ready[2];
  if (::pipe(ready) != 0)
    throw std::runtime_error("pipe failed");
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(ready[0]);
    try {
      TimeFolderWriter w(c, t);
      const auto values = ramp(200000, 7.0);
      const fs::path cloud = w.cloudPath("fluid");
      for (int i = 0; i < 1000; ++i) {
        writeScalarField(cloud / ("field" + std::to_string(i)), values,
                         i % 2 ? WriteFormat::ascii : WriteFormat::binary, w.cloudLocation("fluid"));
        if (i == 2) {
          const char byte = 1;
          if (::write(ready[1], &byte, 1) != 1)
            ::_exit(3);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      w.commit(); // never reached in time: the parent kills the writer long before
    } catch (...) {
      ::_exit(2);
    }
    ::_exit(0);
  }
  ::close(ready[1]);
  char byte = 0;
  const bool started = ::read(ready[0], &byte, 1) == 1;
  ::close(ready[0]);
  // Let it get into the middle of a field, then kill it without any chance to clean up.
  std::this_thread::sleep_for(std::chrono::milliseconds(7));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(started) << "the writer failed before writing its first fields";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the writer finished before it was killed";
  return static_cast<long>(child);
}

TEST(TimeFolderWriter, AWriterKilledMidWayLeavesEarlierTimesUntouched)
{
  ScratchFolder scratch;
  const CaseDirectory c(scratch.makeCase());
  writeTime(c, 0, 0.0);
  writeTime(c, 0.1, 1.0);
  const auto time0 = snapshot(c.root() / "0");
  const auto time01 = snapshot(c.root() / "0.1");
  ASSERT_EQ(time0.size(), 2u);

  // A new time killed mid-write, then a replacement of the latest time killed mid-write.
  const long newTimeWriter = killWriterMidWay(c, 0.2);
  const fs::path leftover = c.root() / TimeFolderWriter::temporaryName("0.2", newTimeWriter);
  EXPECT_TRUE(fs::exists(leftover / "lagrangian" / "fluid" / "field2")) << "the writer was killed mid-way";
  const long replacingWriter = killWriterMidWay(c, 0.1);

  EXPECT_FALSE(fs::exists(c.root() / "0.2")) << "no half-written time folder";
  EXPECT_EQ(snapshot(c.root() / "0"), time0);
  EXPECT_EQ(snapshot(c.root() / "0.1"), time01);
  ASSERT_EQ(c.times().size(), 2u);
  EXPECT_EQ(c.latestTime().name, "0.1");
  EXPECT_EQ(readScalarField(c.root() / "0.1" / "lagrangian" / "fluid" / "p"), ramp(1000, 1.0));

  auto cleaned = c.removeStaleTemporaries();
  std::sort(cleaned.begin(), cleaned.end());
  std::vector<fs::path> expected{leftover, c.root() / TimeFolderWriter::temporaryName("0.1", replacingWriter)};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(cleaned, expected);
  EXPECT_TRUE(hiddenEntries(c.root()).empty());
  EXPECT_EQ(snapshot(c.root() / "0.1"), time01);
  EXPECT_EQ(c.latestTime().name, "0.1");
}

} // namespace
} // namespace gcsph::core
