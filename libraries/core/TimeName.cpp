#include "core/TimeName.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace gcsph::core {

std::string timeName(double t, int precision)
{
  if (!std::isfinite(t))
    throw Error("timeName: time " + std::to_string(t) + " is not finite");
  if (precision < 1 || precision > 17) {
    throw Error("timeName: timePrecision " + std::to_string(precision) +
                " is out of range; use 1 to 17 significant digits (OpenFOAM's default is 6)");
  }
  // printf's %g is exactly OpenFOAM's general format: no trailing zeros, exponent with at
  // least two digits ("1e-05"), fixed notation while the exponent is in [-5, precision).
  char buffer[64];
  const int n = std::snprintf(buffer, sizeof buffer, "%.*g", precision, t);
  std::string name(buffer, static_cast<std::size_t>(n));
  // -0 would name a folder "-0" beside "0": both are time zero.
  if (name == "-0")
    name = "0";
  return name;
}

std::optional<double> parseTimeName(std::string_view name)
{
  if (name.empty())
    return std::nullopt;
  // from_chars takes "inf"/"nan": accept only a leading digit or minus sign (a hidden
  // folder such as ".0.5.tmp-12" or ".5" is never a time), and require the whole name to
  // be consumed so that "0.orig" or "1e" are not times.
  const char c = name.front();
  if (!(c == '-' || (c >= '0' && c <= '9')))
    return std::nullopt;
  double value = 0;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), value);
  if (ec != std::errc() || end != name.data() + name.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

bool isTimeName(std::string_view name)
{
  return parseTimeName(name).has_value();
}

void sortTimeNames(std::vector<std::string>& names)
{
  std::vector<std::pair<double, std::string>> keyed;
  keyed.reserve(names.size());
  for (auto& n : names) {
    const auto t = parseTimeName(n);
    if (!t)
      throw Error("sortTimeNames: '" + n + "' is not a time name (a number such as 0, 0.5 or 1e-05)");
    keyed.emplace_back(*t, std::move(n));
  }
  // Stable: "0.1" and "0.10" (the same time, written by different precisions) keep order.
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < keyed.size(); ++i)
    names[i] = std::move(keyed[i].second);
}

} // namespace gcsph::core
