#pragma once
// A polygonal surface to a VTK XML PolyData file (.vtp) for ParaView, through VTK's own
// writer (appended raw binary data): the points and one polygon cell per face, cell data
// as Float64 arrays (one value per polygon). Used for the rigid bodies' surfaces
// (gcsphMeshSolids). Written to a temporary and renamed (AtomicFile.hpp). Built only with
// GCSPH_WITH_VTK (GCSPH_HAVE_VTK is then defined).
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gcsph::io {

struct SurfacePolygons {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::int64_t>> polygons;            // point indices, counter-clockwise from outside
  std::map<std::string, std::vector<double>> cellScalars;     // one value per polygon
};

// Throws a core::Error naming the file if a polygon has fewer than 3 points or an index out
// of range, a cell array has the wrong length, or VTK fails to write it.
void writeSurfaceVtp(const std::filesystem::path& file, const SurfacePolygons& surface);

}  // namespace gcsph::io
