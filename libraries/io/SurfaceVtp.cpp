#include "io/SurfaceVtp.hpp"

#include "core/Error.hpp"
#include "io/PolyDataFile.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>


namespace gcsph::io {

void writeSurfaceVtp(const std::filesystem::path& file, const SurfacePolygons& surface)
{
  const auto np = static_cast<std::int64_t>(surface.points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  for (vtkIdType i = 0; i < np; ++i) points->SetPoint(i, surface.points[std::size_t(i)].data());

  vtkNew<vtkCellArray> polys;
  for (std::size_t c = 0; c < surface.polygons.size(); ++c) {
    const auto& poly = surface.polygons[c];
    if (poly.size() < 3)
      throw core::Error("cannot write " + file.string() + ": polygon " + std::to_string(c) + " has " +
                        std::to_string(poly.size()) + " points (at least 3)");
    std::vector<vtkIdType> ids;
    for (const std::int64_t k : poly) {
      if (k < 0 || k >= np)
        throw core::Error("cannot write " + file.string() + ": polygon " + std::to_string(c) + " names point " +
                          std::to_string(k) + " of " + std::to_string(np));
      ids.push_back(static_cast<vtkIdType>(k));
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }

  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(polys);
  for (const auto& [name, values] : surface.cellScalars) {
    if (values.size() != surface.polygons.size())
      throw core::Error("cannot write " + file.string() + ": cell array '" + name + "' has " +
                        std::to_string(values.size()) + " values for " + std::to_string(surface.polygons.size()) +
                        " polygons");
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
    data->GetCellData()->AddArray(a);
  }

  writePolyDataFile(file, data);
}

}  // namespace gcsph::io
