#include "io/ParticleVtp.hpp"

#include "core/Error.hpp"
#include "io/PolyDataFile.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>


namespace gcsph::io {

void writeParticlesVtp(const std::filesystem::path& file, const PointCloudData& data)
{
  const vtkIdType n = static_cast<vtkIdType>(data.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, data.points[i].data());

  // One vertex cell per particle: ParaView draws points only for cells.
  vtkNew<vtkCellArray> vertices;
  vertices->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i) vertices->InsertNextCell(1, &i);

  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(vertices);
  vtkPointData* pd = poly->GetPointData();

  vtkNew<vtkIntArray> cloud;
  cloud->SetName("cloud");
  cloud->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) cloud->SetValue(i, data.cloud[i]);
  pd->AddArray(cloud);
  for (const auto& [name, v] : data.scalars) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, v[i]);
    pd->AddArray(a);
  }
  for (const auto& [name, v] : data.vectors) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) a->SetTypedTuple(i, v[i].data());
    pd->AddArray(a);
  }
  for (const auto& [name, v] : data.labels) {
    vtkNew<vtkIntArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, v[i]);
    pd->AddArray(a);
  }
  if (data.vectors.count("U")) pd->SetActiveVectors("U");

  vtkNew<vtkStringArray> names;
  names->SetName("cloudNames");
  for (const auto& c : data.cloudNames) names->InsertNextValue(c);
  poly->GetFieldData()->AddArray(names);

  writePolyDataFile(file, poly);
}

}  // namespace gcsph::io
