#pragma once
// Reference data of etc/referenceData/ (e.g. ghia1982-re100.dat): '#' comments (the
// header naming the source), then sections
//   [u-vertical-centreline]  # y  u
//   1.0000  1.00000
//   ...
// each a name in brackets and rows of two numbers: the coordinate along the line and the
// value. A '#' starts a comment anywhere on a line.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace gcsph::io {

struct ReferenceSection {
  std::string name;
  std::vector<std::array<double, 2>> points;  // (coordinate, value), in file order
  int line = 0;                               // of the [name] line
};

// Every section of the file, in file order. A missing file, a row before the first
// section, a row that is not two numbers, an empty or duplicate section throws a
// core::FatalIOError naming the file and line.
std::vector<ReferenceSection> readReferenceSections(const std::filesystem::path& file);

// The section `name`; an Error listing the file's sections when it has none of that name.
ReferenceSection readReferenceSection(const std::filesystem::path& file, const std::string& name);

}  // namespace gcsph::io
