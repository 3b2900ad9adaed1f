// io/ParticleVtp.hpp + io/PointCloudData.hpp: a time folder with a fluid and a boundary
// cloud written to .vtp and read back by VTK's own reader: point count, coordinates,
// every field (missing ones filled: 0, bodyId -1), the cloud array and its names.
#include "core/Error.hpp"
#include "core/FieldIO.hpp"
#include "io/ParticleVtp.hpp"
#include "io/PointCloudData.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

namespace gcsph::test {
namespace {

TEST(ParticleVtp, RoundTripThroughVtk)
{
  const auto dir = std::filesystem::temp_directory_path() / ("gcsphVtp-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto fluid = dir / "0.5/lagrangian/fluid", boundary = dir / "0.5/lagrangian/boundary";
  std::filesystem::create_directories(fluid);
  std::filesystem::create_directories(boundary);
  using core::WriteFormat;
  core::writeVectorField(fluid / "positions", std::vector<core::Vector>{{0, 0, 0}, {1, 2, 3}, {0.5, 0.5, 0.5}},
                         WriteFormat::binary);
  core::writeVectorField(fluid / "U", std::vector<core::Vector>{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, WriteFormat::binary);
  core::writeScalarField(fluid / "p", std::vector<double>{1.5, 2.5, 3.5}, WriteFormat::ascii);
  core::writeLabelField(fluid / "kind", std::vector<std::int32_t>{0, 0, 0}, WriteFormat::ascii);
  core::writeVectorField(boundary / "positions", std::vector<core::Vector>{{9, 9, 9}, {8, 8, 8}}, WriteFormat::ascii);
  core::writeVectorField(boundary / "U", std::vector<core::Vector>{{7, 7, 7}, {6, 6, 6}}, WriteFormat::ascii);
  core::writeScalarField(boundary / "p", std::vector<double>{-1, -2}, WriteFormat::ascii);
  core::writeLabelField(boundary / "kind", std::vector<std::int32_t>{1, 2}, WriteFormat::ascii);
  core::writeScalarField(boundary / "dS", std::vector<double>{0.01, 0.02}, WriteFormat::ascii);
  core::writeLabelField(boundary / "bodyId", std::vector<std::int32_t>{-1, 3}, WriteFormat::ascii);

  const io::PointCloudData data = io::readPointClouds(dir / "0.5");
  ASSERT_EQ(data.size(), 5u);
  const auto file = dir / "VTK/case_1.vtp";
  io::writeParticlesVtp(file, data);

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 5);
  EXPECT_EQ(poly->GetNumberOfVerts(), 5);
  double x[3];
  poly->GetPoint(1, x);
  EXPECT_EQ(x[2], 3.0);
  poly->GetPoint(3, x);
  EXPECT_EQ(x[0], 9.0);
  vtkPointData* pd = poly->GetPointData();
  for (const char* name : {"cloud", "U", "p", "kind", "dS", "bodyId"}) ASSERT_NE(pd->GetArray(name), nullptr) << name;
  EXPECT_EQ(pd->GetArray("U")->GetNumberOfComponents(), 3);
  EXPECT_EQ(pd->GetArray("U")->GetComponent(4, 1), 6.0);
  EXPECT_EQ(pd->GetArray("p")->GetComponent(2, 0), 3.5);
  EXPECT_EQ(pd->GetArray("cloud")->GetComponent(2, 0), 0.0);
  EXPECT_EQ(pd->GetArray("cloud")->GetComponent(3, 0), 1.0);
  EXPECT_EQ(pd->GetArray("kind")->GetComponent(4, 0), 2.0);
  EXPECT_EQ(pd->GetArray("dS")->GetComponent(0, 0), 0.0);      // fluid: filled with 0
  EXPECT_EQ(pd->GetArray("dS")->GetComponent(4, 0), 0.02);
  EXPECT_EQ(pd->GetArray("bodyId")->GetComponent(0, 0), -1.0);  // fluid: no body
  EXPECT_EQ(pd->GetArray("bodyId")->GetComponent(4, 0), 3.0);
  auto* names = vtkStringArray::SafeDownCast(poly->GetFieldData()->GetAbstractArray("cloudNames"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(0), "fluid");
  EXPECT_EQ(names->GetValue(1), "boundary");
  std::filesystem::remove_all(dir);
}

TEST(ParticleVtp, MismatchedFieldLengthIsAnError)
{
  const auto dir = std::filesystem::temp_directory_path() / ("gcsphVtpBad-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "0/lagrangian/fluid");
  core::writeVectorField(dir / "0/lagrangian/fluid/positions", std::vector<core::Vector>{{0, 0, 0}},
                         core::WriteFormat::ascii);
  core::writeScalarField(dir / "0/lagrangian/fluid/p", std::vector<double>{1, 2}, core::WriteFormat::ascii);
  EXPECT_THROW(io::readPointClouds(dir / "0"), core::Error);
  EXPECT_THROW(io::readPointClouds(dir / "1"), core::Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gcsph::test
