#pragma once
// One lexical token of an OpenFOAM-syntax dictionary (Lexer.hpp makes them, Parser.hpp
// reads them). Tokens keep their byte range so that gcsphDictionary -set can splice a new
// value into the original text, leaving the rest of the file byte-for-byte unchanged.
#include <cstddef>
#include <string>
#include <string_view>

namespace gcsph::core {

struct Token {
  enum class Kind {
    word,         // bare word: keyword, name, bool, ...
    string,       // "quoted string"; text holds the contents with escapes resolved
    number,       // finite number; text as written, value in `number`
    macro,        // $name, $../name, $a/b; text holds the name without '$'
    directive,    // #include; text holds the name without '#'
    punctuation,  // one of { } ( ) ;
    end           // end of the input
  };

  Kind kind = Kind::end;
  std::string text;
  double number = 0.0;
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in bytes
  std::size_t begin = 0;  // byte range [begin, end) in the source text
  std::size_t end = 0;

  bool isPunctuation(char c) const { return kind == Kind::punctuation && text.size() == 1 && text[0] == c; }
};

// Digits only: the syntax of the length N of a list N( ... ) or N{v} (Parser), which the
// writer must therefore mark on a list written right after such a number (DictionaryWriter).
inline bool unsignedIntegerText(std::string_view s)
{
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace gcsph::core
