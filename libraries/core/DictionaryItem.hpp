#pragma once
// One element of an entry's value: a word, a "string", a number or a ( list ). An entry
// `key a (1 2 3);` holds the items [word a, list (1 2 3)].
#include "core/Error.hpp"

#include <memory>
#include <string>
#include <vector>

namespace gcsph::core {

struct DictionaryItem {
  enum class Kind { word, string, number, list };

  Kind kind = Kind::word;
  std::string text;  // word, string contents, or the number as written (round-trips exactly)
  double number = 0.0;
  std::vector<DictionaryItem> list;

  // Where the item was written (shared file name: a 10^5-element list pays one string).
  std::shared_ptr<const std::string> file;
  int line = 0;
  int column = 0;

  SourceLocation where() const { return SourceLocation{file ? *file : std::string(), line, column}; }

  // For messages: "word 'abc'", "string \"abc\"", "number 1.5", "a list of 3 elements".
  std::string describe() const;

  // Same content; source locations are ignored (parse(write(d)) == d).
  bool operator==(const DictionaryItem& other) const;

  static DictionaryItem makeWord(std::string w);
  static DictionaryItem makeString(std::string s);
  static DictionaryItem makeNumber(double v);  // shortest text that reads back to v
  static DictionaryItem makeList(std::vector<DictionaryItem> elements);
};

}  // namespace gcsph::core
