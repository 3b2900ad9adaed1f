#pragma once
// Parser of OpenFOAM-syntax dictionaries (DESIGN.md, Case directory): entries
// `key value...;` and `key { ... }`, lists `( )` and `N( )`, uniform lists `N{v}`,
// `#include "file"` (relative to the including file), macros `$name`, `$../name`,
// `$a/b` (as a value: the entry's value or a copy of its dictionary; at the start of an
// entry: the dictionary's entries merged in). Hostile input is bounded: nesting depth,
// include depth and the number of values macros may create are limited.
#include "core/Dictionary.hpp"
#include "core/Token.hpp"

#include <cstddef>
#include <memory>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gcsph::core {

class Parser {
public:
  static constexpr int maxDepth = 64;                       // nested { } and ( )
  static constexpr std::size_t maxValues = 4'000'000;       // values created by macros and N{v}

  static Dictionary parseFile(const std::filesystem::path& file);
  static Dictionary parseText(std::string_view text, const std::string& fileName,
                              const std::optional<std::filesystem::path>& includeDir);

private:
  struct Source {
    std::string name;            // for messages and source ranges
    std::shared_ptr<const std::string> sharedName;  // the same, for items
    std::filesystem::path dir;   // where its #include files are
    bool canInclude = true;
    std::string text;
    std::vector<Token> tokens;
    std::size_t pos = 0;
  };

  explicit Parser(std::string fileName);

  Dictionary parseTop(Source& src);
  void parseEntries(Source& src, Dictionary& dict, const Token* open, int depth);
  void parseEntry(Source& src, Dictionary& dict, const Token& keyword, int depth);
  void parseValue(Source& src, Dictionary& dict, DictionaryEntry& entry, const Token& keyword, int depth);
  DictionaryItem parseList(Source& src, const Token& open, int depth);
  bool parseElement(Source& src, std::vector<DictionaryItem>& out, int depth);  // false: not an element
  DictionaryItem parseUniformList(Source& src, const Token& count, int depth);
  void include(Source& src, Dictionary& dict, const Token& directive, int depth);
  void mergeMacro(Source& src, Dictionary& dict, const Token& macro);
  const DictionaryEntry& resolveMacro(const Source& src, const Token& macro) const;
  DictionaryItem item(const Source& src, const Token& t) const;
  void charge(const Source& src, std::size_t values, const Token& at);
  void checkDuplicate(const Source& src, const Dictionary& dict, const Token& keyword) const;

  [[noreturn]] void fail(const Source& src, const Token& at, const std::string& message,
                         const std::string& keyword = {}) const;

  std::shared_ptr<const std::string> file_;   // the top-level file's name
  std::vector<std::string> includeNames_;     // the #include chain, for cycle messages
  std::vector<std::filesystem::path> includePaths_;
  std::vector<Dictionary*> scopes_;           // enclosing dictionaries, innermost last
  std::vector<std::pair<const Dictionary*, std::string>> defining_;  // entries being parsed
  std::size_t values_ = 0;
};

}  // namespace gcsph::core
