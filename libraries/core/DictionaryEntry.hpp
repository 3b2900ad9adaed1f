#pragma once
// One entry of a Dictionary: `keyword value...;` or `keyword { ... }`.
#include "core/DictionaryItem.hpp"
#include "core/DictionarySourceRange.hpp"
#include "core/Error.hpp"

#include <memory>
#include <string>
#include <vector>

namespace gcsph::core {

class Dictionary;

struct DictionaryEntry {
  std::string keyword;
  SourceLocation where;               // of the keyword
  std::vector<DictionaryItem> value;  // empty for a sub-dictionary
  std::unique_ptr<Dictionary> dict;   // set for a sub-dictionary
  // The value's text (or the sub-dictionary's `{ ... }`) in the file that holds it; not
  // valid for entries copied by a macro, which live elsewhere.
  DictionarySourceRange range;
  // Merged in by `$dict;`: a later explicit entry of the same keyword overrides it
  // instead of being a duplicate (OpenFOAM's behaviour for macro-merged defaults).
  bool inherited = false;

  DictionaryEntry();
  DictionaryEntry(const DictionaryEntry& other);  // deep copy of the sub-dictionary
  DictionaryEntry(DictionaryEntry&&) noexcept;
  DictionaryEntry& operator=(const DictionaryEntry& other);
  DictionaryEntry& operator=(DictionaryEntry&&) noexcept;
  ~DictionaryEntry();

  bool isDict() const { return dict != nullptr; }
  // "word 'abc'", "a dictionary", "3 values (1 2 3)"... for messages.
  std::string describe() const;
};

}  // namespace gcsph::core
