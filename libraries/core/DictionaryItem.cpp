#include "core/DictionaryItem.hpp"

#include <charconv>

namespace gcsph::core {

std::string DictionaryItem::describe() const
{
  switch (kind) {
  case Kind::word: return "word '" + text + "'";
  case Kind::string: return "string \"" + text + "\"";
  case Kind::number: return "number " + text;
  case Kind::list:
    return list.size() == 1 ? "a list of 1 element" : "a list of " + std::to_string(list.size()) + " elements";
  }
  return {};
}

bool DictionaryItem::operator==(const DictionaryItem& other) const
{
  if (kind != other.kind) return false;
  if (kind == Kind::number) return number == other.number;
  if (kind == Kind::list) return list == other.list;
  return text == other.text;
}

DictionaryItem DictionaryItem::makeWord(std::string w)
{
  DictionaryItem i;
  i.kind = Kind::word;
  i.text = std::move(w);
  return i;
}

DictionaryItem DictionaryItem::makeString(std::string s)
{
  DictionaryItem i;
  i.kind = Kind::string;
  i.text = std::move(s);
  return i;
}

DictionaryItem DictionaryItem::makeNumber(double v)
{
  DictionaryItem i;
  i.kind = Kind::number;
  i.number = v;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  i.text.assign(buf, r.ptr);
  return i;
}

DictionaryItem DictionaryItem::makeList(std::vector<DictionaryItem> elements)
{
  DictionaryItem i;
  i.kind = Kind::list;
  i.list = std::move(elements);
  return i;
}

}  // namespace gcsph::core
