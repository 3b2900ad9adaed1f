#include "core/DictionarySettingUsed.hpp"

#include <algorithm>

namespace gcsph::core {

std::string formatSettingsUsed(const std::vector<SettingUsed>& settings, const std::string& title)
{
  std::size_t keyWidth = 0, valueWidth = 0;
  for (const auto& s : settings) {
    keyWidth = std::max(keyWidth, s.key.size());
    valueWidth = std::max(valueWidth, s.value.size());
  }
  std::string out;
  if (!title.empty()) out += title + "\n";
  for (const auto& s : settings) {
    std::string line = "    " + s.key + std::string(keyWidth - s.key.size() + 2, ' ') + s.value;
    if (s.isDefault) line += std::string(valueWidth - s.value.size() + 2, ' ') + "(default)";
    out += line + "\n";
  }
  return out;
}

}  // namespace gcsph::core
