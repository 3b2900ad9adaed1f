#pragma once
// The ParaView collection file (.pvd) of a time series: one <DataSet timestep="t"
// file="..."/> per time, files relative to the .pvd's folder. ParaView opens it as one
// data set with a time slider.
#include <filesystem>
#include <string>
#include <vector>

namespace gcsph::io {

struct PvdEntry {
  double time = 0;
  std::string file;  // relative to the .pvd file's folder
};

// The XML text; times written in shortest round-trip form. Throws an Error if a file
// name holds a character that needs XML escaping (", &, <, >).
std::string formatPvd(const std::vector<PvdEntry>& entries);

// Writes formatPvd(entries) atomically.
void writePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries);

}  // namespace gcsph::io
