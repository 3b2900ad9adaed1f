#pragma once
// The settings report: every get/getOrDefault of a Dictionary records what it returned,
// so an executable can log "every setting used, defaults included" (STYLE.md, Habits).
#include <string>

namespace gcsph::core {

struct SettingUsed {
  std::string key;    // scoped from the file's top level, e.g. "solids/sphere/density"
  std::string value;  // as it would be written in the dictionary
  bool isDefault = false;

  bool operator==(const SettingUsed&) const = default;
};

// The table a log prints of them is core::formatSettings (Log.hpp).

}  // namespace gcsph::core
