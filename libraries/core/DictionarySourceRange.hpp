#pragma once
// A byte range [begin, end) of a dictionary file's text: where an entry's value was
// written, so that gcsphDictionary -set replaces exactly that text and nothing else.
#include <cstddef>
#include <string>

namespace gcsph::core {

struct DictionarySourceRange {
  std::string file;  // the file (as named when read) holding the text; empty: none
  std::size_t begin = 0;
  std::size_t end = 0;

  bool valid() const { return !file.empty(); }
};

}  // namespace gcsph::core
