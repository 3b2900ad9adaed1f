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

}  // namespace gcsph::solids::detail
