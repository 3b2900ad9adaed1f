#pragma once
// Writes a vtkPolyData as a VTK XML PolyData file (.vtp: appended raw little-endian binary,
// uncompressed, what ParaView reads fastest) through a temporary name renamed when complete,
// so a crash never leaves a half-written file (AtomicFile.hpp). Shared by the particle
// clouds (ParticleVtp) and the body surfaces (SurfaceVtp). Needs VTK 9.
#include <filesystem>

class vtkPolyData;

namespace gcsph::io {

// Creates the parent folder; throws core::Error naming the file when VTK cannot write it.
void writePolyDataFile(const std::filesystem::path& file, vtkPolyData* data);

}  // namespace gcsph::io
