#pragma once
// The settings report: every get/getOrDefault of a Dictionary records what it returned,
// so an executable can log "every setting used, defaults included" (STYLE.md, Habits).
#include <string>
#include <vector>

namespace gcsph::core {

struct SettingUsed {
  std::string key;    // scoped from the file's top level, e.g. "solids/sphere/density"
  std::string value;  // as it would be written in the dictionary
  bool isDefault = false;

  bool operator==(const SettingUsed&) const = default;
};

// An aligned table, one setting a line: "    key   value   (default)".
std::string formatSettingsUsed(const std::vector<SettingUsed>& settings, const std::string& title = {});

}  // namespace gcsph::core
