#pragma once
// Small helpers of the solids' dictionary readers (SolidsDict, ShapeDictionary, SolidsState,
// PrescribedTable): where an entry is and how it is named in messages.
#include "core/Dictionary.hpp"

#include <string>

namespace gcsph::solids::detail {

// "scope/key" of an entry of d, as messages name it.
std::string scoped(const core::Dictionary& d, const std::string& key);
// Where the entry `key` of d is; d's own location when it has no such entry.
const core::SourceLocation& whereOf(const core::Dictionary& d, const std::string& key);
// v with 10 significant digits, for messages.
std::string number(double v);

}  // namespace gcsph::solids::detail
