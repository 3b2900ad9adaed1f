#include "solids/DictionaryLookup.hpp"

#include <sstream>

namespace gcsph::solids::detail {

std::string scoped(const core::Dictionary& d, const std::string& key)
{
  return d.scope().empty() ? key : d.scope() + "/" + key;
}

const core::SourceLocation& whereOf(const core::Dictionary& d, const std::string& key)
{
  const core::DictionaryEntry* e = d.findEntry(key);
  return e ? e->where : d.where();
}

std::string number(double v)
{
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

void addFoamHeader(core::Dictionary& out, std::string_view object, std::string_view timeName)
{
  core::Dictionary& header = out.addSubDict("FoamFile");
  core::DictionaryItem version;  // "2.0" as OpenFOAM writes it
  version.kind = core::DictionaryItem::Kind::number;
  version.text = "2.0";
  version.number = 2.0;
  header.setItems("version", {version});
  header.set<std::string>("format", "ascii");
  header.set<std::string>("class", "dictionary");
  header.setItems("location", {core::DictionaryItem::makeString(std::string(timeName))});
  header.set<std::string>("object", std::string(object));
}

}  // namespace gcsph::solids::detail
