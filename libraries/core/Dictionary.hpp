#pragma once
// An OpenFOAM-syntax dictionary (DESIGN.md, Case directory): read from a file or from
// memory, queried with typed, scoped lookups ("solids/sphere/density"), checked for
// unknown keywords, written back in OpenFOAM layout. Every get/getOrDefault is recorded
// for the settings report shared by all sub-dictionaries of one file.
//
//   auto d = Dictionary::read("system/controlDict");
//   d.checkKeys({"startTime", "endTime", "deltaT", "writeInterval"});
//   double endTime = d.get<double>("endTime");
//   double dt = d.getOrDefault("deltaT", 1e-4);
#include "core/DictionaryConvert.hpp"
#include "core/DictionaryEntry.hpp"
#include "core/DictionaryItem.hpp"
#include "core/DictionarySettingUsed.hpp"
#include "core/DictionarySourceRange.hpp"
#include "core/Error.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace gcsph::core {

class Dictionary {
public:
  // An empty top-level dictionary (to be filled with set/addSubDict and written).
  Dictionary();

  // Reads `file`; messages name it as given. #include paths are relative to the including file.
  static Dictionary read(const std::filesystem::path& file);
  // Parses `text`; messages name `fileName`. #include is resolved relative to `includeDir`
  // and is an error when none is given (parsing untrusted text never opens files).
  static Dictionary parse(std::string_view text, const std::string& fileName = "<input>",
                          const std::optional<std::filesystem::path>& includeDir = std::nullopt);

  // --- lookup; keys may be scoped: "a/b/c" ---
  bool found(std::string_view key) const;
  bool isDict(std::string_view key) const;
  // Throws FatalIOError when missing or not a dictionary.
  const Dictionary& subDict(std::string_view key) const;
  // Keywords in file order (FoamFile header excluded).
  std::vector<std::string> keys() const;
  // nullptr when absent.
  const DictionaryEntry* findEntry(std::string_view key) const;

  // Missing key, wrong type, out-of-range number: FatalIOError with file:line:column.
  template <DictionaryValue T>
  T get(std::string_view key) const;
  template <DictionaryValue T>
  T getOrDefault(std::string_view key, const T& defaultValue) const;
  std::string getOrDefault(std::string_view key, const char* defaultValue) const;
  // A word from a fixed set; the message of a wrong word lists the choices.
  std::string getEnum(std::string_view key, std::initializer_list<std::string_view> choices) const;
  std::string getEnumOrDefault(std::string_view key, std::initializer_list<std::string_view> choices,
                               std::string_view defaultValue) const;

  // Every keyword of this dictionary (not of its sub-dictionaries) must be in `allowed`
  // (FoamFile is always allowed). Unknown keywords: one FatalIOError, a line per keyword,
  // each with file:line:column and a "did you mean" hint when one is close.
  void checkKeys(std::initializer_list<std::string_view> allowed) const;
  void checkKeys(const std::vector<std::string>& allowed) const;

  // What get/getOrDefault returned so far, on this dictionary or any sub-dictionary of
  // the same file, in first-use order.
  std::vector<SettingUsed> settingsUsed() const;

  // --- building ---
  // Sets (adds or replaces) `key`; a scoped key creates missing sub-dictionaries.
  // A std::string is written as a word when it is one, else as a quoted string.
  template <DictionaryValue T>
  void set(std::string_view key, const T& value);
  void setItems(std::string_view key, std::vector<DictionaryItem> value);
  // The sub-dictionary `key`, created when absent.
  Dictionary& addSubDict(std::string_view key);

  // --- writing (DictionaryWriter.hpp): FoamFile header, 4-space indent ---
  std::string toString() const;
  // Written to a temporary name and renamed, so a crash never leaves half a file.
  void write(const std::filesystem::path& file) const;

  // --- context ---
  const std::string& fileName() const { return *file_; }
  // "" for the top level, else "solids/sphere".
  const std::string& scope() const { return scope_; }
  // Of the keyword that opened this sub-dictionary; the file alone for the top level.
  const SourceLocation& where() const { return where_; }
  // Where a new entry would go: before the closing '}' (end of file for the top level).
  const DictionarySourceRange& bodyEnd() const { return bodyEnd_; }
  const std::vector<DictionaryEntry>& entries() const { return entries_; }

  // Same entries with the same values in the same order; the FoamFile header and
  // source locations are ignored.
  bool operator==(const Dictionary& other) const;

private:
  friend class Parser;

  struct Lookup {
    const Dictionary* parent = nullptr;  // deepest dictionary reached
    const DictionaryEntry* entry = nullptr;
    std::string missing;  // the component not found (when entry is null)
    const DictionaryEntry* notDict = nullptr;  // a component that should have been a dictionary
  };
  Lookup lookup(std::string_view key) const;
  const DictionaryEntry& requireValue(std::string_view key) const;
  std::string fullKey(std::string_view key) const;
  void record(std::string_view key, std::string value, bool isDefault) const;
  DictionaryEntry* findLocal(std::string_view keyword);
  const DictionaryEntry* findLocal(std::string_view keyword) const;
  DictionaryEntry& insert(DictionaryEntry entry);
  void replace(std::size_t index, DictionaryEntry entry);
  std::unique_ptr<Dictionary> makeChild(const std::string& keyword, SourceLocation where) const;
  // After a copy into another place (macro expansion): new scope, ranges no longer valid.
  void rebase(const std::string& scope, const std::shared_ptr<const std::string>& file,
              const std::shared_ptr<std::vector<SettingUsed>>& log);

  std::vector<DictionaryEntry> entries_;
  std::unordered_map<std::string, std::size_t> index_;
  std::string scope_;
  std::shared_ptr<const std::string> file_;
  std::shared_ptr<std::vector<SettingUsed>> log_;
  SourceLocation where_;
  DictionarySourceRange bodyEnd_;
};

// The values a dictionary or a value holds, each list element, nested list and entry counted
// (the parser's measure of a dictionary's size, Parser::maxValues).
std::size_t countValues(const std::vector<DictionaryItem>& items);
std::size_t countValues(const Dictionary& d);

}  // namespace gcsph::core
