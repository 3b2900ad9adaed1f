#include "core/CaseDirectory.hpp"

#include "core/Error.hpp"
#include "core/TimeFolderWriter.hpp"
#include "core/TimeName.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <limits>
#include <signal.h>
#include <unistd.h>

namespace gcsph::core {

namespace fs = std::filesystem;

namespace {

std::string_view trim(std::string_view s)
{
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && isSpace(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back()))
    s.remove_suffix(1);
  return s;
}

// A process that still runs may still be writing its temporary (EPERM: it runs, as
// another user).
bool processRuns(long pid)
{
  if (pid <= 0)
    return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

std::string listTimes(const std::vector<CaseDirectory::Time>& times)
{
  if (times.empty())
    return "the case has no time folders";
  std::string s = "the case has times ";
  constexpr std::size_t shown = 8;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times.size() > shown && i == shown / 2) {
      s += "..., ";
      i = times.size() - shown / 2;
    }
    s += times[i].name;
    if (i + 1 < times.size())
      s += ", ";
  }
  return s;
}

// One item of a -time list: a value (lower == upper) or an inclusive range.
struct TimeRange {
  double lower;
  double upper;
};

TimeRange parseTimeItem(std::string_view item, std::string_view spec)
{
  const auto bad = [&](const std::string& why) {
    return Error("-time '" + std::string(spec) + "': " + why +
                 "; use a time (0.5), a range (0:1, :1, 1:) or a comma-separated list of them (0.1,0.5:1)");
  };
  const auto number = [&](std::string_view s) {
    s = trim(s);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
      throw bad("'" + std::string(s) + "' is not a number");
    }
    return v;
  };
  item = trim(item);
  if (item.empty())
    throw bad("empty item");
  const auto colon = item.find(':');
  if (colon == std::string_view::npos) {
    const double v = number(item);
    return {v, v};
  }
  if (item.find(':', colon + 1) != std::string_view::npos)
    throw bad("'" + std::string(item) + "' has two ':'");
  const auto lo = trim(item.substr(0, colon));
  const auto hi = trim(item.substr(colon + 1));
  constexpr double inf = std::numeric_limits<double>::infinity();
  TimeRange r{lo.empty() ? -inf : number(lo), hi.empty() ? inf : number(hi)};
  if (r.lower > r.upper)
    throw bad("range '" + std::string(item) + "' is empty (its start is after its end)");
  return r;
}

} // namespace

CaseDirectory::CaseDirectory(fs::path root) : root_(std::move(root))
{
  std::error_code ec;
  if (!fs::is_directory(root_, ec)) {
    throw Error("case directory '" + root_.string() +
                "' does not exist or is not a folder; give the case with -case DIR");
  }
  std::string missing;
  for (const char* sub : {"system", "constant"}) {
    if (!fs::is_directory(root_ / sub, ec))
      missing += (missing.empty() ? "" : " and ") + std::string(sub) + "/";
  }
  if (!missing.empty()) {
    throw Error("'" + root_.string() + "' is not a case directory: " + missing +
                " missing (a case has system/ and constant/; copy a tutorial to start one)");
  }
}

fs::path CaseDirectory::systemPath(std::string_view name) const
{
  return name.empty() ? root_ / "system" : root_ / "system" / fs::path(name);
}

fs::path CaseDirectory::constantPath(std::string_view name) const
{
  return name.empty() ? root_ / "constant" : root_ / "constant" / fs::path(name);
}

fs::path CaseDirectory::timePath(std::string_view timeName) const
{
  return root_ / fs::path(timeName);
}

fs::path CaseDirectory::timePath(double time, int precision) const
{
  return root_ / timeName(time, precision);
}

std::vector<CaseDirectory::Time> CaseDirectory::times() const
{
  std::vector<Time> found;
  std::error_code ec;
  for (fs::directory_iterator it(root_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto value = parseTimeName(name);
    if (!value)
      continue;
    std::error_code typeError;
    if (!it->is_directory(typeError))
      continue;
    found.push_back({*value, name});
  }
  if (ec)
    throw Error("cannot list the time folders of case '" + root_.string() + "': " + ec.message());
  std::sort(found.begin(), found.end(),
            [](const Time& a, const Time& b) { return a.value < b.value || (a.value == b.value && a.name < b.name); });
  for (std::size_t i = 1; i < found.size(); ++i) {
    if (found[i].value == found[i - 1].value) {
      throw Error("case '" + root_.string() + "': time folders '" + found[i - 1].name + "' and '" + found[i].name +
                  "' both name time " + found[i - 1].name + "; remove or rename one of them");
    }
  }
  return found;
}

CaseDirectory::Time CaseDirectory::latestTime() const
{
  const auto all = times();
  if (all.empty())
    throw Error("case '" + root_.string() + "' has no time folders (run the pre-processing to write 0/)");
  return all.back();
}

CaseDirectory::Time CaseDirectory::startTime() const
{
  const auto all = times();
  if (all.empty())
    throw Error("case '" + root_.string() + "' has no time folders (run the pre-processing to write 0/)");
  return all.front();
}

std::vector<CaseDirectory::Time> CaseDirectory::selectTimes(std::string_view spec, double relativeTolerance) const
{
  std::vector<TimeRange> ranges;
  std::string_view rest = spec;
  while (true) {
    const auto comma = rest.find(',');
    ranges.push_back(parseTimeItem(rest.substr(0, comma), spec));
    if (comma == std::string_view::npos)
      break;
    rest.remove_prefix(comma + 1);
  }
  const auto slack = [&](double v) { return std::isfinite(v) ? relativeTolerance * std::max(1.0, std::abs(v)) : 0.0; };
  const auto all = times();
  std::vector<Time> selected;
  for (const auto& t : all) {
    const bool hit = std::any_of(ranges.begin(), ranges.end(), [&](const TimeRange& r) {
      return t.value >= r.lower - slack(r.lower) && t.value <= r.upper + slack(r.upper);
    });
    if (hit)
      selected.push_back(t);
  }
  if (selected.empty()) {
    throw Error("-time '" + std::string(spec) + "' selects no time folder of case '" + root_.string() + "'; " +
                listTimes(all));
  }
  return selected;
}

std::vector<fs::path> CaseDirectory::removeStaleTemporaries() const
{
  std::vector<fs::path> handled;
  std::vector<std::pair<fs::path, TimeFolderWriter::Temporary>> stale;
  std::error_code ec;
  for (fs::directory_iterator it(root_, ec), end; !ec && it != end; it.increment(ec)) {
    const auto temporary = TimeFolderWriter::parseTemporaryName(it->path().filename().string());
    if (!temporary)
      continue;
    if (temporary->pid != static_cast<long>(::getpid()) && processRuns(temporary->pid))
      continue;
    stale.emplace_back(it->path(), *temporary);
  }
  if (ec)
    throw Error("cannot list case '" + root_.string() + "' to clean stale temporaries: " + ec.message());
  for (const auto& [path, temporary] : stale) {
    const fs::path final = root_ / temporary.timeName;
    std::error_code err;
    if (temporary.displaced && !fs::exists(final, err)) {
      // The writer died after renaming the old time away and before renaming the new one
      // in: the old one is the last complete version of this time.
      fs::rename(path, final, err);
    } else {
      fs::remove_all(path, err);
    }
    if (err) {
      throw Error("cannot clean stale temporary '" + path.string() + "': " + err.message() + "; remove it by hand");
    }
    handled.push_back(path);
  }
  return handled;
}

} // namespace gcsph::core
