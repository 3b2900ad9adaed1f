#pragma once
// The tabular files of postProcessing (gcsphSample's .xy, gcsphCompareLines' .dat):
// comment lines starting with '#', the last of them before the data naming the columns,
// then one row per line, columns separated by blanks:
//   # sampled by gcsphSample, time 0.5, line uVertical
//   # distance x y z Ux Uy Uz p
//   0 0.5 0 0.05 0 0 0 12.5
// Numbers are written in std::to_chars' shortest form, which reads back to the same bits
// (a sample read back compares exactly); "nan" stands for a missing value.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace gcsph::io {

struct Table {
  std::vector<std::string> comments;  // lines before the column names, without "# "
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // each of columns.size() values

  // The index of column `name`; an Error naming the table's columns when absent.
  // `source` (a file name) is put in the message.
  std::size_t column(std::string_view name, std::string_view source = "the table") const;
  // All values of column `index`.
  std::vector<double> values(std::size_t index) const;
};

// The file's text. Throws an Error if a row's length differs from the column count or a
// column name is not one word.
std::string formatTable(const Table& table);

// Writes formatTable(table) atomically (AtomicFile.hpp), creating the folders.
void writeTable(const std::filesystem::path& file, const Table& table);

// Reads a table. A missing file, no column line, a row of the wrong length or a word that
// is not a number throws a core::FatalIOError naming the file and line.
Table readTable(const std::filesystem::path& file);

// Shortest round-trip text of a double ("nan", "inf" for those).
std::string formatNumber(double v);

}  // namespace gcsph::io
