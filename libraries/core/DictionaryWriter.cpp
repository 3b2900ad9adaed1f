#include "core/DictionaryWriter.hpp"

#include "core/Dictionary.hpp"
#include "core/Token.hpp"

namespace gcsph::core {

namespace {

constexpr std::size_t keywordWidth = 16;  // OpenFOAM's column for values
constexpr std::size_t inlineListLimit = 10;  // longer lists go one element a line

std::string quoted(const std::string& s)
{
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A list right after a number of integer syntax must carry its length: the reader takes
// "N (" as the length N of the list that follows (Parser::parseElement), so "4 (a b)" would
// read back as one list or fail. Written "4 2(a b)" it reads back as the two items.
void appendLengthAfterInteger(std::string& out, const DictionaryItem* previous, const DictionaryItem& item)
{
  if (previous && previous->kind == DictionaryItem::Kind::number && unsignedIntegerText(previous->text) &&
      item.kind == DictionaryItem::Kind::list)
    out += std::to_string(item.list.size());
}

void appendInline(std::string& out, const DictionaryItem& item)
{
  switch (item.kind) {
  case DictionaryItem::Kind::word:
  case DictionaryItem::Kind::number: out += item.text; break;
  case DictionaryItem::Kind::string: out += quoted(item.text); break;
  case DictionaryItem::Kind::list:
    out += '(';
    for (std::size_t i = 0; i < item.list.size(); ++i) {
      if (i) out += ' ';
      appendLengthAfterInteger(out, i ? &item.list[i - 1] : nullptr, item.list[i]);
      appendInline(out, item.list[i]);
    }
    out += ')';
    break;
  }
}

bool isLong(const DictionaryItem& item)
{
  if (item.kind != DictionaryItem::Kind::list) return false;
  if (item.list.size() > inlineListLimit) return true;
  for (const auto& e : item.list) {
    if (isLong(e)) return true;
  }
  return false;
}

std::string indent(int level) { return std::string(4 * static_cast<std::size_t>(level), ' '); }

// A long list: its length, then '(' on its own line, one element a line, ')'.
void appendBlock(std::string& out, const DictionaryItem& item, int level)
{
  out += std::to_string(item.list.size()) + "\n" + indent(level) + "(\n";
  for (std::size_t k = 0; k < item.list.size(); ++k) {
    const DictionaryItem& e = item.list[k];
    out += indent(level + 1);
    if (isLong(e)) {  // a block starts with its length
      appendBlock(out, e, level + 1);
    } else {
      appendLengthAfterInteger(out, k ? &item.list[k - 1] : nullptr, e);
      appendInline(out, e);
    }
    out += "\n";
  }
  out += indent(level) + ")";
}

void appendEntries(std::string& out, const Dictionary& dict, int level)
{
  for (const auto& e : dict.entries()) {
    if (dict.scope().empty() && e.keyword == "FoamFile") continue;
    out += indent(level) + e.keyword;
    if (e.isDict()) {
      out += "\n" + indent(level) + "{\n";
      appendEntries(out, *e.dict, level + 1);
      out += indent(level) + "}\n";
      if (level == 0) out += "\n";
      continue;
    }
    out += e.keyword.size() < keywordWidth ? std::string(keywordWidth - e.keyword.size(), ' ') : std::string(" ");
    for (std::size_t i = 0; i < e.value.size(); ++i) {
      if (i) out += ' ';
      if (isLong(e.value[i])) {
        appendBlock(out, e.value[i], level);
      } else {
        appendLengthAfterInteger(out, i ? &e.value[i - 1] : nullptr, e.value[i]);
        appendInline(out, e.value[i]);
      }
    }
    out += ";\n";
  }
}

}  // namespace

std::string formatValue(const std::vector<DictionaryItem>& items)
{
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += ' ';
    appendLengthAfterInteger(out, i ? &items[i - 1] : nullptr, items[i]);
    appendInline(out, items[i]);
  }
  return out;
}

std::string writeEntries(const Dictionary& dict, int indentLevel)
{
  std::string out;
  appendEntries(out, dict, indentLevel);
  return out;
}

std::string writeDictionary(const Dictionary& dict, const std::string& objectName)
{
  std::string out =
      "/*--------------------------------*- C++ -*----------------------------------*\\\n"
      "  gcsph: gradient-corrected weakly compressible SPH\n"
      "\\*---------------------------------------------------------------------------*/\n";
  if (dict.isDict("FoamFile")) {
    out += "FoamFile\n{\n" + writeEntries(dict.subDict("FoamFile"), 1) + "}\n";
  } else {
    Dictionary header;
    DictionaryItem version;  // "2.0" as OpenFOAM writes it, not the shortest "2"
    version.kind = DictionaryItem::Kind::number;
    version.text = "2.0";
    version.number = 2.0;
    header.setItems("version", {version});
    header.set<std::string>("format", "ascii");
    header.set<std::string>("class", "dictionary");
    header.set<std::string>("object", objectName);
    out += "FoamFile\n{\n" + writeEntries(header, 1) + "}\n";
  }
  out += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
  out += writeEntries(dict, 0);
  out += "\n// ************************************************************************* //\n";
  return out;
}

}  // namespace gcsph::core
