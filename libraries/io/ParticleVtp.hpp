#pragma once
// Particles to a VTK XML PolyData file (.vtp) for ParaView, through VTK's own writer
// (vtkXMLPolyDataWriter, appended raw binary data): one polydata with every point as a
// vertex cell, every field of PointCloudData as point data (scalars as Float64, vectors
// as 3-component Float64, labels as Int32), the `cloud` Int32 point array (the index
// into cloudNames: 0 fluid, 1 boundary) and the cloud names as the field-data string
// array `cloudNames`. Written to a temporary and renamed (AtomicFile.hpp).
// Built only with GCSPH_WITH_VTK (GCSPH_HAVE_VTK is then defined).
#include "io/PointCloudData.hpp"

#include <filesystem>

namespace gcsph::io {

// Throws a core::Error naming the file if VTK fails to write it.
void writeParticlesVtp(const std::filesystem::path& file, const PointCloudData& data);

}  // namespace gcsph::io
