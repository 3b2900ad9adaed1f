#include "io/ReferenceTable.hpp"

#include "core/Error.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

namespace gcsph::io {

namespace {

bool parseDouble(const std::string& w, double& v)
{
  const char* b = w.data();
  if (!w.empty() && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, w.data() + w.size(), v);
  return ec == std::errc() && p == w.data() + w.size();
}

}  // namespace

std::vector<ReferenceSection> readReferenceSections(const std::filesystem::path& file)
{
  std::ifstream in(file);
  if (!in) throw core::FatalIOError({file.string(), 0, 0}, "cannot open the reference data file");
  std::vector<ReferenceSection> sections;
  std::string raw;
  int lineNo = 0;
  const auto checkNotEmpty = [&] {
    if (!sections.empty() && sections.back().points.empty())
      throw core::FatalIOError({file.string(), sections.back().line, 1},
                               "reference section [" + sections.back().name + "] has no data rows");
  };
  while (std::getline(in, raw)) {
    ++lineNo;
    const std::string line = raw.substr(0, raw.find('#'));
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    if (first.front() == '[') {
      const auto close = line.find(']');
      const auto open = line.find('[');
      std::string rest;
      if (close == std::string::npos || close == open + 1 || (std::istringstream(line.substr(close + 1)) >> rest))
        throw core::FatalIOError({file.string(), lineNo, static_cast<int>(open) + 1},
                                 "expected a section name in brackets, '[name]', found '" + line + "'");
      checkNotEmpty();
      ReferenceSection s;
      s.name = line.substr(open + 1, close - open - 1);
      s.line = lineNo;
      for (const auto& o : sections)
        if (o.name == s.name)
          throw core::FatalIOError({file.string(), lineNo, 1}, "section [" + s.name + "] appears twice (first at line " +
                                                                   std::to_string(o.line) + ")");
      sections.push_back(std::move(s));
      continue;
    }
    if (sections.empty())
      throw core::FatalIOError({file.string(), lineNo, 1}, "data row before the first section '[name]'");
    std::string second, extra;
    words >> second;
    std::array<double, 2> row{};
    if (second.empty() || (words >> extra) || !parseDouble(first, row[0]) || !parseDouble(second, row[1]))
      throw core::FatalIOError({file.string(), lineNo, 1},
                               "expected two numbers (coordinate value) in section [" + sections.back().name +
                                   "], found '" + line + "'");
    sections.back().points.push_back(row);
  }
  checkNotEmpty();
  return sections;
}

ReferenceSection readReferenceSection(const std::filesystem::path& file, const std::string& name)
{
  const auto sections = readReferenceSections(file);
  std::string names;
  for (const auto& s : sections) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw core::Error(file.string() + " has no section [" + name + "]; its sections are: " + names);
}

}  // namespace gcsph::io
