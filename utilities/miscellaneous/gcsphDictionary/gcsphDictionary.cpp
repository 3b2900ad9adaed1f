// gcsphDictionary: query and edit OpenFOAM-syntax dictionaries from scripts, like
// OpenFOAM's foamDictionary (STYLE.md, The workflow):
//   gcsphDictionary system/controlDict -entry endTime               prints the value
//   gcsphDictionary constant/solidsDict -entry solids/sphere -keywords
//   gcsphDictionary constant/solidsDict -entry solids/sphere/density -set 1500
//   gcsphDictionary system/controlDict -expand                      includes and macros resolved
// -set splices the new value into the file at the entry's recorded source range, so the
// rest of the file (comments, layout) stays byte-for-byte as it was.
#include "core/CommandLine.hpp"
#include "core/Dictionary.hpp"
#include "core/DictionaryWriter.hpp"
#include "core/Error.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using gcsph::core::Dictionary;
using gcsph::core::DictionaryEntry;
using gcsph::core::Error;

std::string readFile(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read '" + file + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return std::move(s).str();
}

// Written to a temporary name and renamed: an interrupted -set never leaves half a file.
void writeFile(const std::string& file, const std::string& text)
{
  const std::string tmp = file + ".gcsphDictionary.tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw Error("cannot write '" + tmp + "'");
  }
  std::filesystem::rename(tmp, file);
}

// The new value, checked by parsing it as an entry: it must be a value, not a dictionary.
void checkValue(const std::string& value)
{
  const Dictionary d = Dictionary::parse("value " + value + ";", "-set");
  if (d.isDict("value")) throw Error("-set: the value must not be a dictionary");
}

void setEntry(const std::string& file, const std::string& key, const std::string& value)
{
  checkValue(value);
  const Dictionary d = Dictionary::read(file);
  const DictionaryEntry* e = d.findEntry(key);
  std::string target;
  std::string text;
  if (e) {
    if (e->isDict()) throw Error("-set: '" + key + "' is a dictionary; set its entries one by one");
    if (!e->range.valid()) {
      throw Error("-set: the value of '" + key + "' comes from a macro-merged dictionary; set it where it is defined");
    }
    target = e->range.file;
    text = readFile(target);
    text.replace(e->range.begin, e->range.end - e->range.begin, value);
  } else {
    // A new entry goes at the end of its dictionary, which must exist.
    const std::size_t slash = key.rfind('/');
    const std::string parentKey = slash == std::string::npos ? std::string() : key.substr(0, slash);
    const std::string keyword = slash == std::string::npos ? key : key.substr(slash + 1);
    const Dictionary& parent = parentKey.empty() ? d : d.subDict(parentKey);
    if (!parent.bodyEnd().valid()) {
      throw Error("-set: the dictionary '" + parentKey + "' comes from a macro; add '" + keyword + "' where it is defined");
    }
    target = parent.bodyEnd().file;
    text = readFile(target);
    std::size_t at = parent.bodyEnd().begin;
    const std::size_t depth = parentKey.empty() ? 0 : 1 + std::count(parentKey.begin(), parentKey.end(), '/');
    std::string line = std::string(4 * depth, ' ') + keyword + " " + value + ";\n";
    if (parentKey.empty()) {
      if (!text.empty() && text.back() != '\n') line = "\n" + line;
    } else {
      // Before the closing '}': at the start of its line when it stands alone there.
      std::size_t lineStart = text.rfind('\n', at == 0 ? 0 : at - 1);
      lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
      if (text.find_first_not_of(" \t", lineStart) == at) {
        at = lineStart;
      } else {
        line = "\n" + line;
      }
    }
    text.insert(at, line);
  }
  const std::string original = readFile(target);
  writeFile(target, text);
  try {
    (void)Dictionary::read(file);  // the edited file must still read
  } catch (const Error&) {
    writeFile(target, original);
    throw;
  }
}

int run(int argc, char* argv[])
{
  namespace po = gcsph::core::po;
  // "-set -5": Boost would read "-5" as an option; pass a value starting with '-' adjacently.
  std::vector<std::string> args(argv, argv + argc);
  for (std::size_t i = 1; i + 1 < args.size(); ++i) {
    if ((args[i] == "-set" || args[i] == "--set") && !args[i + 1].empty() && args[i + 1][0] == '-') {
      args[i] = "-set=" + args[i + 1];
      args.erase(args.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    }
  }
  std::vector<const char*> cargv;
  for (const auto& a : args) cargv.push_back(a.c_str());

  gcsph::core::CommandLine cl("gcsphDictionary", "Queries and edits an OpenFOAM-syntax dictionary file.",
                              {.caseDir = false, .times = false, .backend = false, .threads = false, .noBanner = false});
  po::options_description own("gcsphDictionary options");
  own.add_options()("entry", po::value<std::string>(), "the entry to act on, scoped with '/': solids/sphere/density")(
      "keywords", "list the keywords of the dictionary (of the -entry sub-dictionary)")(
      "set", po::value<std::string>(), "replace (or add) the -entry's value in place, keeping the rest of the file")(
      "expand", "print the dictionary with #include and $macros resolved");
  cl.addOptions(own);
  cl.addArgument("FILE", "the dictionary file");
  if (auto rc = cl.parseOrExit(static_cast<int>(cargv.size()), cargv.data())) return *rc;

  const std::string file = cl.argument("FILE");
  const std::string key = cl.given("entry") ? cl.get<std::string>("entry") : std::string();
  if (cl.given("set")) {
    if (key.empty()) throw Error("gcsphDictionary: -set needs -entry (see gcsphDictionary -help)");
    setEntry(file, key, cl.get<std::string>("set"));
    return 0;
  }
  const Dictionary d = Dictionary::read(file);
  if (cl.given("expand")) {
    std::cout << d.toString();
    return 0;
  }
  if (cl.given("keywords")) {
    const Dictionary& scope = key.empty() ? d : d.subDict(key);
    for (const auto& k : scope.keys()) std::cout << k << "\n";
    return 0;
  }
  if (!key.empty()) {
    const DictionaryEntry* e = d.findEntry(key);
    if (!e) (void)d.subDict(key);  // throws the "not found" message with its hint
    if (e->isDict()) {
      std::cout << "{\n" << gcsph::core::writeEntries(*e->dict, 1) << "}\n";
    } else {
      std::cout << gcsph::core::formatValue(e->value) << "\n";
    }
    return 0;
  }
  std::cout << d.toString();
  return 0;
}

}  // namespace

int main(int argc, char* argv[]) { return gcsph::core::runMain(argc, argv, run); }
