#include "core/Log.hpp"

#include <algorithm>
#include <iostream>
#include <sstream>

namespace gcsph::core {

Log::Log(std::ostream& out, LogLevel threshold) : out_(&out), threshold_(threshold) {}

Log::Log(LogLevel threshold) : Log(std::cout, threshold) {}

void Log::info(std::string_view line)
{
  if (threshold_ > LogLevel::info) return;
  // Flushed: a solver's progress lines must reach a redirected log (`> log; tail -f log`)
  // as they are written, not in 4 KiB blocks.
  *out_ << line << '\n';
  out_->flush();
}

void Log::warning(std::string_view line)
{
  ++warnings_;
  // Flushed so that a warning is in the log before a crash that may follow it.
  *out_ << "--> gcsph warning: " << line << std::endl;
}

void Log::raw(std::string_view text)
{
  *out_ << text;
  out_->flush();
}

void Log::settings(std::string_view title, std::span<const SettingUsed> rows)
{
  if (threshold_ > LogLevel::info) return;
  *out_ << formatSettings(title, rows);
  out_->flush();
}

std::string formatSettings(std::string_view title, std::span<const SettingUsed> rows)
{
  std::size_t keyWidth = 0;
  std::size_t valueWidth = 0;
  for (const auto& r : rows) {
    keyWidth = std::max(keyWidth, r.key.size());
    if (r.isDefault) valueWidth = std::max(valueWidth, r.value.size());
  }
  std::ostringstream os;
  os << title << ":\n";
  if (rows.empty()) os << "    (none)\n";
  for (const auto& r : rows) {
    os << "    " << r.key << std::string(keyWidth - r.key.size() + 2, ' ') << r.value;
    // Only defaulted rows are padded, so no line ends in blanks.
    if (r.isDefault) os << std::string(valueWidth - r.value.size() + 2, ' ') << "(default)";
    os << '\n';
  }
  return os.str();
}

}  // namespace gcsph::core
