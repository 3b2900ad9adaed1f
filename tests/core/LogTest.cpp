#include "core/Log.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

namespace gcsph::core {
namespace {

TEST(Log, InfoAndWarningLines)
{
  std::ostringstream out;
  Log log(out);
  log.info("Time = 0.1");
  log.warning("3 particles put back on the fluid side");
  log.info("Time = 0.2");
  EXPECT_EQ(out.str(), "Time = 0.1\n--> gcsph warning: 3 particles put back on the fluid side\nTime = 0.2\n");
  EXPECT_EQ(log.warnings(), 1u);
}

// A stream buffer that only counts how often it is synchronised (flushed).
class SyncCounter : public std::stringbuf {
public:
  int syncs = 0;

protected:
  int sync() override
  {
    ++syncs;
    return std::stringbuf::sync();
  }
};

TEST(Log, EveryLineIsFlushedForARedirectedLog)
{
  SyncCounter buffer;
  std::ostream out(&buffer);
  Log log(out);
  log.info("Step 1/10");
  EXPECT_EQ(buffer.syncs, 1);
  log.warning("w");
  EXPECT_EQ(buffer.syncs, 2);
  log.info("Step 2/10");
  EXPECT_EQ(buffer.syncs, 3);
  EXPECT_EQ(buffer.str(), "Step 1/10\n--> gcsph warning: w\nStep 2/10\n");
}

TEST(Log, WarningThresholdDropsInfoButCountsWarnings)
{
  std::ostringstream out;
  Log log(out, LogLevel::warning);
  log.info("progress");
  log.settings("Settings", std::vector<SettingUsed>{{"a", "1", false}});
  log.warning("w1");
  log.warning("w2");
  log.raw("banner\n");
  EXPECT_EQ(out.str(), "--> gcsph warning: w1\n--> gcsph warning: w2\nbanner\n");
  EXPECT_EQ(log.warnings(), 2u);
  EXPECT_EQ(log.threshold(), LogLevel::warning);
}

TEST(Log, SettingsTableIsAligned)
{
  const std::vector<SettingUsed> rows{{"endTime", "2.5", false},
                                     {"writeFormat", "binary", true},
                                     {"solids/sphere/density", "1500", false},
                                     {"deltaT", "1e-4", true}};
  EXPECT_EQ(formatSettings("Settings of system/controlDict", rows),
            "Settings of system/controlDict:\n"
            "    endTime                2.5\n"
            "    writeFormat            binary  (default)\n"
            "    solids/sphere/density  1500\n"
            "    deltaT                 1e-4    (default)\n");
  std::ostringstream out;
  Log log(out);
  log.settings("Settings of system/controlDict", rows);
  EXPECT_EQ(out.str(), formatSettings("Settings of system/controlDict", rows));
}

TEST(Log, EmptySettingsTable)
{
  EXPECT_EQ(formatSettings("Settings of constant/solidsDict", {}), "Settings of constant/solidsDict:\n    (none)\n");
}

}  // namespace
}  // namespace gcsph::core
