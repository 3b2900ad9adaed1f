// io/Table.hpp: round trip to the same bits, nan, column lookup, bad files named by line.
#include "core/Error.hpp"
#include "io/Table.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>

namespace gcsph::test {
namespace {

std::filesystem::path scratch(const std::string& name)
{
  auto dir = std::filesystem::temp_directory_path() / ("gcsphIoTest-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(Table, RoundTripsExactly)
{
  io::Table t;
  t.comments = {"made by a test"};
  t.columns = {"distance", "Ux", "p"};
  t.rows = {{0, 0.1 + 0.2, -1e-300}, {1.0 / 3, std::nan(""), 12345.678}};
  const auto file = scratch("t.xy");
  io::writeTable(file, t);
  const io::Table r = io::readTable(file);
  EXPECT_EQ(r.comments, t.comments);
  EXPECT_EQ(r.columns, t.columns);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.rows[0][1], 0.1 + 0.2);
  EXPECT_EQ(r.rows[1][0], 1.0 / 3);
  EXPECT_TRUE(std::isnan(r.rows[1][1]));
  EXPECT_EQ(r.column("p"), 2u);
  EXPECT_EQ(r.values(2)[1], 12345.678);
  EXPECT_FALSE(std::filesystem::exists(file.parent_path() / (".t.xy.tmp-" + std::to_string(::getpid()))));
}

TEST(Table, MissingColumnNamesTheColumns)
{
  io::Table t;
  t.columns = {"x", "Ux"};
  try {
    t.column("Uy", "line.xy");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_STREQ(e.what(), "line.xy has no column 'Uy'; its columns are: x Ux");
  }
}

TEST(Table, BadRowsAreNamedByLine)
{
  const auto file = scratch("bad.xy");
  std::ofstream(file) << "# x y\n1 2\n3\n";
  try {
    io::readTable(file);
    FAIL();
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(e.message().find("row of 1 values, expected 2"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "# x y\n1 abc\n";
  EXPECT_THROW(io::readTable(file), core::FatalIOError);
  std::ofstream(file) << "1 2\n";
  EXPECT_THROW(io::readTable(file), core::FatalIOError);
  io::Table t;
  t.columns = {"x"};
  t.rows = {{1, 2}};
  EXPECT_THROW(io::formatTable(t), core::Error);
}

}  // namespace
}  // namespace gcsph::test
