#pragma once
// The comparisons of system/compareLinesDict (gcsphCompareLines), one sub-dictionary each:
//   comparisons
//   {
//       uVertical
//       {
//           line        uVertical;              // a sample set of system/sampleDict
//           field       Ux;                     // a column of its .xy
//           abscissa    y;                      // x | y | z | distance: the .xy column used
//                                               // as coordinate along the line
//           reference   "ghia1982-re100.dat";   // file (see resolveReferenceFile)
//           section     u-vertical-centreline;  // [section] of that file
//           scale       1;                      // deviation = |value - ref| / scale (U_lid)
//           excludeEnds yes;                    // leave out reference points at the ends
//       }                                       // of the sampled line (wall values)
//   }
// Defaults: abscissa distance, scale 1, excludeEnds no. The name of the comparison names
// its output postProcessing/compareLines/<time>/<name>.dat.
#include "core/Dictionary.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gcsph::io {

struct LineComparison {
  std::string name;
  std::string line;
  std::string field;
  std::string abscissa = "distance";
  std::string reference;
  std::string section;
  double scale = 1;
  bool excludeEnds = false;
  core::SourceLocation where;  // of the comparison's keyword
};

// Reads every comparison. Throws a core::FatalIOError naming the file, line and keyword
// for a missing `comparisons` or an empty one, unknown keywords (with "did you mean"),
// an abscissa other than x|y|z|distance, a scale that is not > 0, a missing required
// keyword (line, field, reference, section).
std::vector<LineComparison> readLineComparisons(const core::Dictionary& compareLinesDict);

// Finds a reference file: an absolute path as it is; else the first of
// <caseRoot>/<name> and <dir>/<name> for each of `searchDirs` that exists. Throws an
// Error listing every place looked at when none does.
std::filesystem::path resolveReferenceFile(const std::string& name, const std::filesystem::path& caseRoot,
                                           const std::vector<std::filesystem::path>& searchDirs);

}  // namespace gcsph::io
