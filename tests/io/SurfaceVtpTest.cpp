// io/SurfaceVtp.hpp: a polygonal surface written to .vtp and read back by VTK's own reader
// (points, polygons, a cell array), and its rejections.
#include "core/Error.hpp"
#include "io/SurfaceVtp.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

namespace gcsph::test {
namespace {

// A unit square pyramid: a quadrilateral base and four triangles.
io::SurfacePolygons pyramid()
{
  io::SurfacePolygons s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
  s.polygons = {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  s.cellScalars["bodyId"] = {7, 7, 7, 7, 7};
  return s;
}

TEST(SurfaceVtp, RoundTripThroughVtk)
{
  const auto dir = std::filesystem::temp_directory_path() / ("gcsphSurfaceVtp-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto file = dir / "VTK/solids_pyramid_0.vtp";
  io::writeSurfaceVtp(file, pyramid());

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 5);
  ASSERT_EQ(poly->GetNumberOfPolys(), 5);
  EXPECT_EQ(poly->GetNumberOfVerts(), 0);
  double x[3];
  poly->GetPoint(4, x);
  EXPECT_EQ(x[2], 1.0);
  vtkNew<vtkIdList> ids;
  poly->GetCellPoints(0, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 4);
  EXPECT_EQ(ids->GetId(1), 3);
  vtkDataArray* body = poly->GetCellData()->GetArray("bodyId");
  ASSERT_NE(body, nullptr);
  EXPECT_EQ(body->GetNumberOfTuples(), 5);
  EXPECT_EQ(body->GetTuple1(4), 7.0);
  // Written through a temporary: nothing else left in the folder.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir / "VTK")) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(SurfaceVtp, RejectsBadPolygonsAndCellArrays)
{
  const auto dir = std::filesystem::temp_directory_path() / ("gcsphSurfaceVtpBad-" + std::to_string(::getpid()));
  auto s = pyramid();
  s.polygons[1] = {0, 1};
  EXPECT_THROW(io::writeSurfaceVtp(dir / "a.vtp", s), core::Error);
  s = pyramid();
  s.polygons[2] = {0, 1, 5};
  EXPECT_THROW(io::writeSurfaceVtp(dir / "a.vtp", s), core::Error);
  s = pyramid();
  s.cellScalars["bodyId"].pop_back();
  EXPECT_THROW(io::writeSurfaceVtp(dir / "a.vtp", s), core::Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.vtp"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gcsph::test
