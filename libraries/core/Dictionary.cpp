#include "core/Dictionary.hpp"

#include "core/DictionaryWriter.hpp"
#include "core/Parser.hpp"
#include "core/Spelling.hpp"

#include <algorithm>
#include <fstream>
#include <system_error>

namespace gcsph::core {

namespace {

constexpr std::string_view headerKeyword = "FoamFile";

std::string scopeName(const std::string& scope)
{
  return scope.empty() ? std::string("the top-level dictionary") : "dictionary '" + scope + "'";
}

// The settings report shows values, not pages of numbers.
std::string abbreviated(std::string text)
{
  constexpr std::size_t limit = 72;
  if (text.size() > limit) text = text.substr(0, limit - 3) + "...";
  return text;
}

}  // namespace

std::size_t countValues(const std::vector<DictionaryItem>& items)
{
  std::size_t n = items.size();
  for (const auto& i : items) n += countValues(i.list);
  return n;
}

std::size_t countValues(const Dictionary& d)
{
  std::size_t n = d.entries().size();
  for (const auto& e : d.entries()) n += e.dict ? countValues(*e.dict) : countValues(e.value);
  return n;
}

Dictionary::Dictionary()
    : file_(std::make_shared<const std::string>("<dictionary>")),
      log_(std::make_shared<std::vector<SettingUsed>>())
{
  where_.file = *file_;
}

Dictionary Dictionary::read(const std::filesystem::path& file) { return Parser::parseFile(file); }

Dictionary Dictionary::parse(std::string_view text, const std::string& fileName,
                             const std::optional<std::filesystem::path>& includeDir)
{
  return Parser::parseText(text, fileName, includeDir);
}

const DictionaryEntry* Dictionary::findLocal(std::string_view keyword) const
{
  const auto it = index_.find(std::string(keyword));
  return it == index_.end() ? nullptr : &entries_[it->second];
}

DictionaryEntry* Dictionary::findLocal(std::string_view keyword)
{
  const auto it = index_.find(std::string(keyword));
  return it == index_.end() ? nullptr : &entries_[it->second];
}

Dictionary::Lookup Dictionary::lookup(std::string_view key) const
{
  Lookup r;
  const Dictionary* d = this;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = key.find('/', start);
    const std::string_view component = key.substr(start, slash == std::string_view::npos ? slash : slash - start);
    r.parent = d;
    const DictionaryEntry* e = d->findLocal(component);
    if (!e) {
      r.missing = std::string(component);
      return r;
    }
    if (slash == std::string_view::npos) {
      r.entry = e;
      return r;
    }
    if (!e->isDict()) {
      r.notDict = e;
      return r;
    }
    d = e->dict.get();
    start = slash + 1;
  }
}

std::string Dictionary::fullKey(std::string_view key) const
{
  return scope_.empty() ? std::string(key) : scope_ + "/" + std::string(key);
}

bool Dictionary::found(std::string_view key) const { return lookup(key).entry != nullptr; }

bool Dictionary::isDict(std::string_view key) const
{
  const DictionaryEntry* e = lookup(key).entry;
  return e && e->isDict();
}

const DictionaryEntry* Dictionary::findEntry(std::string_view key) const { return lookup(key).entry; }

namespace {

[[noreturn]] void missing(const Dictionary& parent, const std::string& missingKeyword, const std::string& keyword)
{
  std::string message = "required entry not found in " + scopeName(parent.scope());
  const std::string hint = closestMatch(missingKeyword, parent.keys());
  if (!hint.empty()) message += "; did you mean '" + hint + "'?";
  throw FatalIOError(parent.where(), message, keyword);
}

}  // namespace

const DictionaryEntry& Dictionary::requireValue(std::string_view key) const
{
  const Lookup r = lookup(key);
  if (r.notDict) {
    throw FatalIOError(r.notDict->where,
                       "'" + r.notDict->keyword + "' is " + r.notDict->describe() + ", not a dictionary",
                       fullKey(key));
  }
  if (!r.entry) missing(*r.parent, r.missing, fullKey(key));
  if (r.entry->isDict()) throw FatalIOError(r.entry->where, "expected a value, found a dictionary", fullKey(key));
  return *r.entry;
}

const Dictionary& Dictionary::subDict(std::string_view key) const
{
  const Lookup r = lookup(key);
  if (r.notDict) {
    throw FatalIOError(r.notDict->where,
                       "'" + r.notDict->keyword + "' is " + r.notDict->describe() + ", not a dictionary",
                       fullKey(key));
  }
  if (!r.entry) missing(*r.parent, r.missing, fullKey(key));
  if (!r.entry->isDict()) {
    throw FatalIOError(r.entry->where, "expected a dictionary, found " + r.entry->describe(), fullKey(key));
  }
  return *r.entry->dict;
}

std::vector<std::string> Dictionary::keys() const
{
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) {
    if (scope_.empty() && e.keyword == headerKeyword) continue;
    out.push_back(e.keyword);
  }
  return out;
}

void Dictionary::record(std::string_view key, std::string value, bool isDefault) const
{
  const std::string k = fullKey(key);
  value = abbreviated(std::move(value));
  for (auto& s : *log_) {
    if (s.key == k) {
      s.value = std::move(value);
      s.isDefault = isDefault;
      return;
    }
  }
  log_->push_back(SettingUsed{k, std::move(value), isDefault});
}

std::vector<SettingUsed> Dictionary::settingsUsed() const { return *log_; }

template <DictionaryValue T>
T Dictionary::get(std::string_view key) const
{
  const DictionaryEntry& e = requireValue(key);
  T v = fromItems<T>(e, fullKey(key));
  record(key, formatValue(e.value), false);
  return v;
}

template <DictionaryValue T>
T Dictionary::getOrDefault(std::string_view key, const T& defaultValue) const
{
  const Lookup r = lookup(key);
  if (!r.entry && !r.notDict) {
    record(key, formatValue(toItems<T>(defaultValue)), true);
    return defaultValue;
  }
  return get<T>(key);
}

std::string Dictionary::getOrDefault(std::string_view key, const char* defaultValue) const
{
  return getOrDefault<std::string>(key, std::string(defaultValue));
}

namespace {

void checkChoice(const DictionaryEntry& e, const std::string& word, std::initializer_list<std::string_view> choices,
                 const std::string& keyword)
{
  std::vector<std::string> names;
  for (auto c : choices) {
    if (c == word) return;
    names.emplace_back(c);
  }
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) list += (i ? ", '" : "'") + names[i] + "'";
  std::string message = "expected one of " + list + ", found '" + word + "'";
  const std::string hint = closestMatch(word, names);
  if (!hint.empty()) message += "; did you mean '" + hint + "'?";
  throw FatalIOError(e.value.front().where(), message, keyword);
}

}  // namespace

std::string Dictionary::getEnum(std::string_view key, std::initializer_list<std::string_view> choices) const
{
  const DictionaryEntry& e = requireValue(key);
  std::string word = fromItems<std::string>(e, fullKey(key));
  checkChoice(e, word, choices, fullKey(key));
  record(key, formatValue(e.value), false);
  return word;
}

std::string Dictionary::getEnumOrDefault(std::string_view key, std::initializer_list<std::string_view> choices,
                                         std::string_view defaultValue) const
{
  const Lookup r = lookup(key);
  if (!r.entry && !r.notDict) {
    record(key, formatValue(toItems<std::string>(std::string(defaultValue))), true);
    return std::string(defaultValue);
  }
  return getEnum(key, choices);
}

void Dictionary::checkKeys(std::initializer_list<std::string_view> allowed) const
{
  checkKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void Dictionary::checkKeys(const std::vector<std::string>& allowed) const
{
  const DictionaryEntry* first = nullptr;
  std::string message;
  for (const auto& e : entries_) {
    if (scope_.empty() && e.keyword == headerKeyword) continue;
    if (std::find(allowed.begin(), allowed.end(), e.keyword) != allowed.end()) continue;
    std::string what = "unknown keyword in " + scopeName(scope_);
    const std::string hint = closestMatch(e.keyword, allowed);
    if (!hint.empty()) {
      what += "; did you mean '" + hint + "'?";
    } else {
      what += "; allowed:";
      for (const auto& a : allowed) what += " " + a;
    }
    if (!first) {
      first = &e;
      message = what;
    } else {
      // Appended piece by piece (GCC 12 warns falsely, -Wrestrict, on "literal" + string&&).
      message += '\n';
      message += e.where.str();
      message += ": error: keyword '";
      message += fullKey(e.keyword);
      message += "': ";
      message += what;
    }
  }
  if (first) throw FatalIOError(first->where, message, fullKey(first->keyword));
}

DictionaryEntry& Dictionary::insert(DictionaryEntry entry)
{
  index_[entry.keyword] = entries_.size();
  entries_.push_back(std::move(entry));
  return entries_.back();
}

void Dictionary::replace(std::size_t index, DictionaryEntry entry) { entries_[index] = std::move(entry); }

std::unique_ptr<Dictionary> Dictionary::makeChild(const std::string& keyword, SourceLocation where) const
{
  auto child = std::make_unique<Dictionary>();
  child->scope_ = fullKey(keyword);
  child->file_ = file_;
  child->log_ = log_;
  child->where_ = std::move(where);
  return child;
}

void Dictionary::rebase(const std::string& scope, const std::shared_ptr<const std::string>& file,
                        const std::shared_ptr<std::vector<SettingUsed>>& log)
{
  scope_ = scope;
  file_ = file;
  log_ = log;
  bodyEnd_ = {};
  for (auto& e : entries_) {
    e.range = {};
    if (e.dict) e.dict->rebase(fullKey(e.keyword), file, log);
  }
}

namespace {

void checkKeyword(std::string_view keyword)
{
  if (keyword.find('/') != std::string_view::npos || !isWord(keyword)) {
    throw Error("invalid dictionary keyword '" + std::string(keyword) +
                "': a keyword is a word without spaces, quotes, '/', ';', braces or parentheses");
  }
}

}  // namespace

Dictionary& Dictionary::addSubDict(std::string_view key)
{
  Dictionary* d = this;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = key.find('/', start);
    const std::string_view component = key.substr(start, slash == std::string_view::npos ? slash : slash - start);
    checkKeyword(component);
    DictionaryEntry* e = d->findLocal(component);
    if (!e) {
      DictionaryEntry n;
      n.keyword = std::string(component);
      n.where = SourceLocation{*d->file_, 0, 0};
      n.dict = d->makeChild(n.keyword, n.where);
      e = &d->insert(std::move(n));
    } else if (!e->isDict()) {
      throw Error("cannot add the sub-dictionary '" + d->fullKey(component) + "': it is already " + e->describe());
    }
    d = e->dict.get();
    if (slash == std::string_view::npos) return *d;
    start = slash + 1;
  }
}

void Dictionary::setItems(std::string_view key, std::vector<DictionaryItem> value)
{
  const std::size_t slash = key.rfind('/');
  Dictionary& parent = slash == std::string_view::npos ? *this : addSubDict(key.substr(0, slash));
  const std::string_view keyword = slash == std::string_view::npos ? key : key.substr(slash + 1);
  checkKeyword(keyword);
  if (value.empty()) throw Error("cannot set '" + std::string(key) + "' to an empty value");
  DictionaryEntry n;
  n.keyword = std::string(keyword);
  n.where = SourceLocation{*parent.file_, 0, 0};
  n.value = std::move(value);
  const auto it = parent.index_.find(n.keyword);
  if (it == parent.index_.end()) {
    parent.insert(std::move(n));
  } else {
    parent.replace(it->second, std::move(n));
  }
}

template <DictionaryValue T>
void Dictionary::set(std::string_view key, const T& value)
{
  setItems(key, toItems<T>(value));
}

std::string Dictionary::toString() const
{
  std::string object = std::filesystem::path(*file_).filename().string();
  if (object.empty() || object.front() == '<') object = "dictionary";
  return writeDictionary(*this, object);
}

void Dictionary::write(const std::filesystem::path& file) const
{
  const std::string text = toString();
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot write the dictionary file '" + tmp.string() + "'");
    out << text;
    out.close();
    if (!out) throw Error("cannot write the dictionary file '" + tmp.string() + "' (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw Error("cannot rename '" + tmp.string() + "' to '" + file.string() + "': " + ec.message());
}

bool Dictionary::operator==(const Dictionary& other) const
{
  auto skip = [](const Dictionary& d, std::size_t i) {
    return d.scope_.empty() && i < d.entries_.size() && d.entries_[i].keyword == headerKeyword;
  };
  std::size_t i = 0, j = 0;
  while (true) {
    while (skip(*this, i)) ++i;
    while (skip(other, j)) ++j;
    if (i == entries_.size() || j == other.entries_.size()) return i == entries_.size() && j == other.entries_.size();
    const DictionaryEntry& a = entries_[i];
    const DictionaryEntry& b = other.entries_[j];
    if (a.keyword != b.keyword || a.isDict() != b.isDict()) return false;
    if (a.isDict() ? !(*a.dict == *b.dict) : a.value != b.value) return false;
    ++i;
    ++j;
  }
}

// The value types of DictionaryConvert.hpp.
#define GCSPH_DICTIONARY_INSTANTIATE(T)                                              \
  template T Dictionary::get<T>(std::string_view) const;                            \
  template T Dictionary::getOrDefault<T>(std::string_view, const T&) const;         \
  template void Dictionary::set<T>(std::string_view, const T&);
GCSPH_DICTIONARY_INSTANTIATE(double)
GCSPH_DICTIONARY_INSTANTIATE(float)
GCSPH_DICTIONARY_INSTANTIATE(int)
GCSPH_DICTIONARY_INSTANTIATE(std::int64_t)
GCSPH_DICTIONARY_INSTANTIATE(bool)
GCSPH_DICTIONARY_INSTANTIATE(std::string)
using DictionaryVector = std::array<double, 3>;
using DictionaryVectorList = std::vector<std::array<double, 3>>;
GCSPH_DICTIONARY_INSTANTIATE(DictionaryVector)
GCSPH_DICTIONARY_INSTANTIATE(std::vector<double>)
GCSPH_DICTIONARY_INSTANTIATE(DictionaryVectorList)
GCSPH_DICTIONARY_INSTANTIATE(std::vector<std::string>)
#undef GCSPH_DICTIONARY_INSTANTIATE

}  // namespace gcsph::core
