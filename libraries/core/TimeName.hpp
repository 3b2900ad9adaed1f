#pragma once
// OpenFOAM time names: the name of a time folder is the time written in general format
// with `timePrecision` significant digits and no trailing zeros ("0", "0.1", "1e-05",
// "2.5"), as OpenFOAM's Time::timeName does with the controlDict's timePrecision.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gcsph::core {

// OpenFOAM's default controlDict timePrecision.
inline constexpr int defaultTimePrecision = 6;

// The folder name of time `t`, "%.{precision}g". Throws an Error if `t` is not finite or
// `precision` is not in [1, 17].
std::string timeName(double t, int precision = defaultTimePrecision);

// The time a folder name stands for, or nothing if the name is not a time folder's:
// the whole name must be one finite number ("0.5", "1e-05", "-1"); "0.orig", "constant",
// "system", ".0.5.tmp-12", ".5", "inf" and "" are not.
std::optional<double> parseTimeName(std::string_view name);

// True when `name` is a time folder's name (parseTimeName gives a value).
bool isTimeName(std::string_view name);

// Sorts time names by their numeric value (not alphabetically: "2" before "10"); names
// that are not time names throw an Error naming them.
void sortTimeNames(std::vector<std::string>& names);

} // namespace gcsph::core
