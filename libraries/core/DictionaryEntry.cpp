#include "core/DictionaryEntry.hpp"

#include "core/Dictionary.hpp"

namespace gcsph::core {

DictionaryEntry::DictionaryEntry() = default;
DictionaryEntry::DictionaryEntry(DictionaryEntry&&) noexcept = default;
DictionaryEntry& DictionaryEntry::operator=(DictionaryEntry&&) noexcept = default;
DictionaryEntry::~DictionaryEntry() = default;

DictionaryEntry::DictionaryEntry(const DictionaryEntry& other)
    : keyword(other.keyword), where(other.where), value(other.value),
      dict(other.dict ? std::make_unique<Dictionary>(*other.dict) : nullptr), range(other.range),
      inherited(other.inherited)
{
}

DictionaryEntry& DictionaryEntry::operator=(const DictionaryEntry& other)
{
  if (this != &other) *this = DictionaryEntry(other);
  return *this;
}

std::string DictionaryEntry::describe() const
{
  if (isDict()) return "a dictionary";
  if (value.size() == 1) return value.front().describe();
  return std::to_string(value.size()) + " values";
}

}  // namespace gcsph::core
