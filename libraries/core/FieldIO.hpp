#pragma once
// Field files of time folders, OpenFOAM's Lagrangian layout:
// <time>/lagrangian/<cloud>/<field>, each a FoamFile header and a list:
//   ascii:  N\n(\nv0\nv1\n...\n)\n            vectors as (x y z)
//   binary: N(<raw little-endian bytes>)\n    the header stays ASCII, as OpenFOAM does
// Scalars are written as double (OpenFOAM's scalar), labels as int32 (OpenFOAM's label).
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gcsph::core {

enum class WriteFormat { ascii, binary };

// "ascii" | "binary"; anything else throws an Error naming the accepted words.
WriteFormat parseWriteFormat(std::string_view word);
std::string_view writeFormatName(WriteFormat f);

using Vector = std::array<double, 3>;

// What the FoamFile header of a field file says.
struct FieldHeader {
  std::string className;  // scalarField | vectorField | labelField
  std::string object;     // the field's name (the file name)
  std::string location;   // e.g. "0.5/lagrangian/fluid"
  WriteFormat format = WriteFormat::ascii;
};

// Writers: write to `file` (the caller makes the folder). `location` goes in the header.
// ascii numbers are std::to_chars' shortest form, which reads back to the same bits.
// Throw an Error if a value is not finite (fields must be finite, as the readers demand),
// if the file name is not one word (it is the header's object) or if writing fails.
void writeScalarField(const std::filesystem::path& file, std::span<const double> values, WriteFormat format,
                      const std::string& location = {});
void writeVectorField(const std::filesystem::path& file, std::span<const Vector> values, WriteFormat format,
                      const std::string& location = {});
void writeLabelField(const std::filesystem::path& file, std::span<const std::int32_t> values, WriteFormat format,
                     const std::string& location = {});

// Readers: accept either format (the header says which). Any defect (missing header,
// wrong class, count mismatch, truncated data, a non-number) throws a FatalIOError naming
// the file and line.
std::vector<double> readScalarField(const std::filesystem::path& file);
std::vector<Vector> readVectorField(const std::filesystem::path& file);
std::vector<std::int32_t> readLabelField(const std::filesystem::path& file);

// Reads only the header (cheap; used to list and check fields).
FieldHeader readFieldHeader(const std::filesystem::path& file);

}  // namespace gcsph::core
