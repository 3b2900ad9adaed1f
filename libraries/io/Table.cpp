#include "io/Table.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace gcsph::io {

namespace {

std::string joined(const std::vector<std::string>& words)
{
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

// The blank-separated words of a line.
std::vector<std::string_view> split(std::string_view line)
{
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > b) words.push_back(line.substr(b, i - b));
  }
  return words;
}

bool parseNumber(std::string_view w, double& v)
{
  if (w == "nan" || w == "NaN" || w == "-nan") {
    v = std::nan("");
    return true;
  }
  const char* b = w.data();
  if (!w.empty() && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, w.data() + w.size(), v);
  return ec == std::errc() && p == w.data() + w.size();
}

}  // namespace

std::size_t Table::column(std::string_view name, std::string_view source) const
{
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return k;
  throw core::Error(std::string(source) + " has no column '" + std::string(name) + "'; its columns are: " +
                    joined(columns));
}

std::vector<double> Table::values(std::size_t index) const
{
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r.at(index));
  return v;
}

std::string formatNumber(double v)
{
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, ec == std::errc() ? p : buf);
}

std::string formatTable(const Table& table)
{
  for (const auto& c : table.columns)
    if (c.empty() || split(c).size() != 1)
      throw core::Error("table column name '" + c + "' is not one word");
  std::ostringstream os;
  for (const auto& c : table.comments) os << "# " << c << '\n';
  os << "# " << joined(table.columns) << '\n';
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    if (row.size() != table.columns.size())
      throw core::Error("table row " + std::to_string(r) + " has " + std::to_string(row.size()) + " values for " +
                        std::to_string(table.columns.size()) + " columns");
    for (std::size_t k = 0; k < row.size(); ++k) os << (k ? " " : "") << formatNumber(row[k]);
    os << '\n';
  }
  return os.str();
}

void writeTable(const std::filesystem::path& file, const Table& table)
{
  writeFileAtomically(file, formatTable(table));
}

Table readTable(const std::filesystem::path& file)
{
  std::ifstream in(file);
  if (!in) throw core::FatalIOError({file.string(), 0, 0}, "cannot open the table file");
  Table t;
  std::vector<std::string> comments;
  std::string line;
  int lineNo = 0;
  bool haveColumns = false;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto words = split(line);
    if (words.empty()) continue;
    if (words.front().front() == '#') {
      if (t.rows.empty()) {
        // Strip "#" (alone or glued to the first word) and keep the rest.
        std::string rest = line.substr(line.find('#') + 1);
        if (!rest.empty() && rest.front() == ' ') rest.erase(0, 1);
        comments.push_back(rest);
      }
      continue;
    }
    if (!haveColumns) {
      if (comments.empty())
        throw core::FatalIOError({file.string(), lineNo, 1},
                                 "data before the column names: a table starts with a line '# name1 name2 ...'");
      for (const auto w : split(comments.back())) t.columns.emplace_back(w);
      comments.pop_back();
      t.comments = comments;
      haveColumns = true;
    }
    if (words.size() != t.columns.size())
      throw core::FatalIOError({file.string(), lineNo, 1}, "row of " + std::to_string(words.size()) +
                                                               " values, expected " + std::to_string(t.columns.size()) +
                                                               " (columns: " + joined(t.columns) + ")");
    std::vector<double> row(words.size());
    for (std::size_t k = 0; k < words.size(); ++k)
      if (!parseNumber(words[k], row[k]))
        throw core::FatalIOError({file.string(), lineNo, static_cast<int>(words[k].data() - line.data()) + 1},
                                 "expected a number, found '" + std::string(words[k]) + "'");
    t.rows.push_back(std::move(row));
  }
  if (!haveColumns) {
    if (comments.empty()) throw core::FatalIOError({file.string(), 0, 0}, "empty table file: no column names");
    for (const auto w : split(comments.back())) t.columns.emplace_back(w);
    comments.pop_back();
    t.comments = comments;
  }
  return t;
}

}  // namespace gcsph::io
