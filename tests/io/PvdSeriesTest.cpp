// io/PvdSeries.hpp: the collection XML lists every time with its file.
#include "core/Error.hpp"
#include "io/PvdSeries.hpp"

#include <gtest/gtest.h>

namespace gcsph::test {
namespace {

TEST(PvdSeries, ListsEveryTime)
{
  const std::string xml = io::formatPvd({{0, "c_0.vtp"}, {0.1, "c_1.vtp"}, {2.5, "c_2.vtp"}});
  EXPECT_NE(xml.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(xml.find("<DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"c_0.vtp\"/>"), std::string::npos);
  EXPECT_NE(xml.find("timestep=\"0.1\" group=\"\" part=\"0\" file=\"c_1.vtp\""), std::string::npos);
  EXPECT_NE(xml.find("timestep=\"2.5\" group=\"\" part=\"0\" file=\"c_2.vtp\""), std::string::npos);
  EXPECT_THROW(io::formatPvd({{0, "a&b.vtp"}}), core::Error);
}

}  // namespace
}  // namespace gcsph::test
