#include "io/LineComparison.hpp"

#include <cmath>

namespace gcsph::io {

std::vector<LineComparison> readLineComparisons(const core::Dictionary& dict)
{
  dict.checkKeys({"comparisons"});
  const core::Dictionary& all = dict.subDict("comparisons");
  std::vector<LineComparison> out;
  for (const auto& name : all.keys()) {
    if (!all.isDict(name))
      throw core::FatalIOError(all.findEntry(name)->where,
                               "each entry of 'comparisons' is a dictionary '" + name + " { ... }', found " +
                                   all.findEntry(name)->describe(),
                               "comparisons/" + name);
    const core::Dictionary& d = all.subDict(name);
    d.checkKeys({"line", "field", "abscissa", "reference", "section", "scale", "excludeEnds"});
    LineComparison c;
    c.name = name;
    c.where = d.where();
    c.line = d.get<std::string>("line");
    c.field = d.get<std::string>("field");
    c.abscissa = d.getEnumOrDefault("abscissa", {"x", "y", "z", "distance"}, "distance");
    c.reference = d.get<std::string>("reference");
    c.section = d.get<std::string>("section");
    c.scale = d.getOrDefault<double>("scale", 1.0);
    if (!(c.scale > 0) || !std::isfinite(c.scale))
      throw core::FatalIOError(d.findEntry("scale")->where,
                               "scale must be a positive number (the reference scale, e.g. the lid speed)",
                               "comparisons/" + name + "/scale");
    c.excludeEnds = d.getOrDefault<bool>("excludeEnds", false);
    out.push_back(std::move(c));
  }
  if (out.empty()) throw core::FatalIOError(all.where(), "'comparisons' is empty: give at least one comparison");
  return out;
}

std::filesystem::path resolveReferenceFile(const std::string& name, const std::filesystem::path& caseRoot,
                                           const std::vector<std::filesystem::path>& searchDirs)
{
  const std::filesystem::path p(name);
  if (p.is_absolute()) {
    if (std::filesystem::exists(p)) return p;
    throw core::Error("reference file " + name + " does not exist");
  }
  std::vector<std::filesystem::path> tried{caseRoot / p};
  for (const auto& d : searchDirs)
    if (!d.empty()) tried.push_back(d / p);
  std::string list;
  for (const auto& t : tried) {
    if (std::filesystem::exists(t)) return t;
    list += "\n    " + t.string();
  }
  throw core::Error("reference file '" + name + "' not found; looked at:" + list);
}

}  // namespace gcsph::io
