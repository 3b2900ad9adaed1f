#pragma once
// Conversion between an entry's items and the C++ value types of Dictionary::get/set.
#include "core/DictionaryEntry.hpp"
#include "core/DictionaryItem.hpp"

#include <array>
#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gcsph::core {

// The value types of Dictionary::get/getOrDefault/set.
template <class T>
concept DictionaryValue =
    std::same_as<T, double> || std::same_as<T, float> || std::same_as<T, int> || std::same_as<T, std::int64_t> ||
    std::same_as<T, bool> || std::same_as<T, std::string> || std::same_as<T, std::array<double, 3>> ||
    std::same_as<T, std::vector<double>> || std::same_as<T, std::vector<std::array<double, 3>>> ||
    std::same_as<T, std::vector<std::string>>;

// The entry's value as T; a mismatch throws a FatalIOError at the offending item naming
// `keyword`: "expected a number, found word 'abc'".
template <DictionaryValue T>
T fromItems(const DictionaryEntry& entry, const std::string& keyword);

// The items that write `value`.
template <DictionaryValue T>
std::vector<DictionaryItem> toItems(const T& value);

// True when `s` can be written as a bare word (else it needs quotes).
bool isWord(std::string_view s);

}  // namespace gcsph::core
