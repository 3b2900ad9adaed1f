#include "core/DictionaryConvert.hpp"

#include "core/Error.hpp"
#include "core/Token.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace gcsph::core {

namespace {

[[noreturn]] void mismatch(const DictionaryEntry& entry, const std::string& keyword, const std::string& expected)
{
  const SourceLocation where = entry.value.empty() ? entry.where : entry.value.front().where();
  throw FatalIOError(where, "expected " + expected + ", found " + entry.describe(), keyword);
}

[[noreturn]] void badItem(const DictionaryItem& item, const std::string& keyword, const std::string& message)
{
  throw FatalIOError(item.where(), message, keyword);
}

const DictionaryItem& single(const DictionaryEntry& entry, const std::string& keyword, DictionaryItem::Kind kind,
                             const std::string& expected)
{
  if (entry.isDict() || entry.value.size() != 1 || entry.value.front().kind != kind) {
    mismatch(entry, keyword, expected);
  }
  return entry.value.front();
}

bool integerSyntax(std::string_view s)
{
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  return unsignedIntegerText(s);
}

// An integer from a number item: integer syntax is parsed exactly (no rounding through
// double); "1e3" is accepted because it is exactly 1000; "1.5" is not an integer.
std::int64_t toInt64(const DictionaryItem& item, const std::string& keyword, const char* what)
{
  if (integerSyntax(item.text)) {
    std::string_view digits = item.text;
    if (digits[0] == '+') digits.remove_prefix(1);
    std::int64_t v = 0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (ec != std::errc() || ptr != digits.data() + digits.size()) {
      badItem(item, keyword, "number " + item.text + " is out of the range of " + what);
    }
    return v;
  }
  if (item.number != std::floor(item.number)) {
    badItem(item, keyword, "expected an integer, found number " + item.text);
  }
  if (!(item.number >= -9.223372036854775808e18 && item.number < 9.223372036854775808e18)) {
    badItem(item, keyword, "number " + item.text + " is out of the range of " + what);
  }
  return static_cast<std::int64_t>(item.number);
}

std::array<double, 3> toVector(const DictionaryItem& item, const std::string& keyword, bool element)
{
  const std::string what = element ? "each element to be a vector (x y z)" : "a vector (x y z)";
  if (item.kind != DictionaryItem::Kind::list || item.list.size() != 3) {
    badItem(item, keyword, "expected " + what + ", found " + item.describe());
  }
  std::array<double, 3> v{};
  for (std::size_t k = 0; k < 3; ++k) {
    if (item.list[k].kind != DictionaryItem::Kind::number) {
      badItem(item.list[k], keyword, "expected a vector component (a number), found " + item.list[k].describe());
    }
    v[k] = item.list[k].number;
  }
  return v;
}

DictionaryItem numberItem(std::string text, double v)
{
  DictionaryItem i;
  i.kind = DictionaryItem::Kind::number;
  i.text = std::move(text);
  i.number = v;
  return i;
}

}  // namespace

bool isWord(std::string_view s)
{
  if (s.empty() || s[0] == '$' || s[0] == '#') return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '{' || c == '}' || c == '(' || c == ')' ||
        c == ';' || c == '"' || static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
      return false;
    if (c == '/' && i + 1 < s.size() && (s[i + 1] == '/' || s[i + 1] == '*')) return false;
  }
  // Not something the lexer reads as a number (or rejects as nan/inf).
  std::size_t i = 0;
  if (s[i] == '+' || s[i] == '-') ++i;
  if (i < s.size() && s[i] == '.') ++i;
  if (i < s.size() && s[i] >= '0' && s[i] <= '9') return false;
  std::string lower;
  for (std::size_t k = (s[0] == '+' || s[0] == '-') ? 1 : 0; k < s.size(); ++k)
    lower += static_cast<char>(s[k] >= 'A' && s[k] <= 'Z' ? s[k] - 'A' + 'a' : s[k]);
  return lower != "nan" && lower != "inf" && lower != "infinity";
}

template <>
double fromItems<double>(const DictionaryEntry& e, const std::string& k)
{
  return single(e, k, DictionaryItem::Kind::number, "a number").number;
}

template <>
float fromItems<float>(const DictionaryEntry& e, const std::string& k)
{
  const DictionaryItem& item = single(e, k, DictionaryItem::Kind::number, "a number");
  if (std::abs(item.number) > static_cast<double>(std::numeric_limits<float>::max())) {
    badItem(item, k, "number " + item.text + " is out of the range of a float");
  }
  return static_cast<float>(item.number);
}

template <>
std::int64_t fromItems<std::int64_t>(const DictionaryEntry& e, const std::string& k)
{
  return toInt64(single(e, k, DictionaryItem::Kind::number, "an integer"), k, "a 64-bit integer");
}

template <>
int fromItems<int>(const DictionaryEntry& e, const std::string& k)
{
  const DictionaryItem& item = single(e, k, DictionaryItem::Kind::number, "an integer");
  const std::int64_t v = toInt64(item, k, "a 32-bit integer");
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    badItem(item, k, "number " + item.text + " is out of the range of a 32-bit integer");
  }
  return static_cast<int>(v);
}

template <>
bool fromItems<bool>(const DictionaryEntry& e, const std::string& k)
{
  static constexpr const char* expected = "a bool (yes/no, on/off, true/false)";
  if (e.isDict() || e.value.size() != 1 || e.value.front().kind != DictionaryItem::Kind::word) mismatch(e, k, expected);
  const std::string& w = e.value.front().text;
  if (w == "yes" || w == "on" || w == "true") return true;
  if (w == "no" || w == "off" || w == "false") return false;
  mismatch(e, k, expected);
}

template <>
std::string fromItems<std::string>(const DictionaryEntry& e, const std::string& k)
{
  if (e.isDict() || e.value.size() != 1 ||
      (e.value.front().kind != DictionaryItem::Kind::word && e.value.front().kind != DictionaryItem::Kind::string)) {
    mismatch(e, k, "a word or string");
  }
  return e.value.front().text;
}

template <>
std::array<double, 3> fromItems<std::array<double, 3>>(const DictionaryEntry& e, const std::string& k)
{
  if (e.isDict() || e.value.size() != 1) mismatch(e, k, "a vector (x y z)");
  return toVector(e.value.front(), k, false);
}

template <>
std::vector<double> fromItems<std::vector<double>>(const DictionaryEntry& e, const std::string& k)
{
  const DictionaryItem& list = single(e, k, DictionaryItem::Kind::list, "a list of numbers");
  std::vector<double> out;
  out.reserve(list.list.size());
  for (const auto& item : list.list) {
    if (item.kind != DictionaryItem::Kind::number) {
      badItem(item, k, "expected each element to be a number, found " + item.describe());
    }
    out.push_back(item.number);
  }
  return out;
}

template <>
std::vector<std::array<double, 3>> fromItems<std::vector<std::array<double, 3>>>(const DictionaryEntry& e,
                                                                                  const std::string& k)
{
  const DictionaryItem& list = single(e, k, DictionaryItem::Kind::list, "a list of vectors");
  std::vector<std::array<double, 3>> out;
  out.reserve(list.list.size());
  for (const auto& item : list.list) out.push_back(toVector(item, k, true));
  return out;
}

template <>
std::vector<std::string> fromItems<std::vector<std::string>>(const DictionaryEntry& e, const std::string& k)
{
  const DictionaryItem& list = single(e, k, DictionaryItem::Kind::list, "a list of words");
  std::vector<std::string> out;
  out.reserve(list.list.size());
  for (const auto& item : list.list) {
    if (item.kind != DictionaryItem::Kind::word && item.kind != DictionaryItem::Kind::string) {
      badItem(item, k, "expected each element to be a word or string, found " + item.describe());
    }
    out.push_back(item.text);
  }
  return out;
}

template <>
std::vector<DictionaryItem> toItems<double>(const double& v)
{
  if (!std::isfinite(v)) throw Error("cannot write the non-finite number " + std::to_string(v) + " to a dictionary");
  return {DictionaryItem::makeNumber(v)};
}

template <>
std::vector<DictionaryItem> toItems<float>(const float& v)
{
  if (!std::isfinite(v)) throw Error("cannot write the non-finite number " + std::to_string(v) + " to a dictionary");
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text of the float
  // The value is what that text reads back as (0.1, not 0.100000001...), as after a round trip.
  double asRead = 0.0;
  std::from_chars(buf, r.ptr, asRead);
  return {numberItem(std::string(buf, r.ptr), asRead)};
}

template <>
std::vector<DictionaryItem> toItems<int>(const int& v)
{
  return {numberItem(std::to_string(v), static_cast<double>(v))};
}

template <>
std::vector<DictionaryItem> toItems<std::int64_t>(const std::int64_t& v)
{
  return {numberItem(std::to_string(v), static_cast<double>(v))};
}

template <>
std::vector<DictionaryItem> toItems<bool>(const bool& v)
{
  return {DictionaryItem::makeWord(v ? "true" : "false")};
}

template <>
std::vector<DictionaryItem> toItems<std::string>(const std::string& v)
{
  return {isWord(v) ? DictionaryItem::makeWord(v) : DictionaryItem::makeString(v)};
}

template <>
std::vector<DictionaryItem> toItems<std::array<double, 3>>(const std::array<double, 3>& v)
{
  std::vector<DictionaryItem> components;
  for (double x : v) components.push_back(toItems<double>(x).front());
  return {DictionaryItem::makeList(std::move(components))};
}

template <>
std::vector<DictionaryItem> toItems<std::vector<double>>(const std::vector<double>& v)
{
  std::vector<DictionaryItem> elements;
  elements.reserve(v.size());
  for (double x : v) elements.push_back(toItems<double>(x).front());
  return {DictionaryItem::makeList(std::move(elements))};
}

template <>
std::vector<DictionaryItem> toItems<std::vector<std::array<double, 3>>>(const std::vector<std::array<double, 3>>& v)
{
  std::vector<DictionaryItem> elements;
  elements.reserve(v.size());
  for (const auto& x : v) elements.push_back(toItems<std::array<double, 3>>(x).front());
  return {DictionaryItem::makeList(std::move(elements))};
}

template <>
std::vector<DictionaryItem> toItems<std::vector<std::string>>(const std::vector<std::string>& v)
{
  std::vector<DictionaryItem> elements;
  elements.reserve(v.size());
  for (const auto& x : v) elements.push_back(toItems<std::string>(x).front());
  return {DictionaryItem::makeList(std::move(elements))};
}

}  // namespace gcsph::core
