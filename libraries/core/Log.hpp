#pragma once
// Progress lines of an executable, written to stdout (the Allrun scripts save it as
// log.<application>). Two levels: info (progress) and warning (something the user should
// look at, counted so a run can end with "N warnings"). The settings table is the
// "every setting used, including defaults" block each executable's log starts with
// (STYLE.md, Habits).
#include "core/DictionarySettingUsed.hpp"

#include <cstddef>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

namespace gcsph::core {

enum class LogLevel { info, warning };

class Log {
public:
  // Lines below `threshold` are dropped (LogLevel::warning: warnings only).
  explicit Log(std::ostream& out, LogLevel threshold = LogLevel::info);
  // On std::cout.
  explicit Log(LogLevel threshold = LogLevel::info);

  // One progress line, as given, plus a newline.
  void info(std::string_view line);
  // "--> gcsph warning: <line>"; always counted, printed unless the threshold drops it.
  void warning(std::string_view line);
  // Text written unchanged (the banner), not subject to the threshold.
  void raw(std::string_view text);

  // The settings table: a title line, then one row per setting (the rows a Dictionary
  // records, Dictionary::settingsUsed()), keys and values in aligned columns,
  // "(default)" after every defaulted value:
  //   Settings of system/controlDict:
  //     endTime      2.5
  //     writeFormat  binary   (default)
  void settings(std::string_view title, std::span<const SettingUsed> rows);

  std::size_t warnings() const { return warnings_; }
  LogLevel threshold() const { return threshold_; }

private:
  std::ostream* out_;
  LogLevel threshold_;
  std::size_t warnings_ = 0;
};

// The settings table as text (what Log::settings prints).
std::string formatSettings(std::string_view title, std::span<const SettingUsed> rows);

}  // namespace gcsph::core
