#pragma once
// Small helpers of the solids' dictionary readers (SolidsDict, ShapeDictionary, SolidsState,
// PrescribedTable): where an entry is and how it is named in messages.
#include "core/Dictionary.hpp"

#include <string>
#include <string_view>

namespace gcsph::solids::detail {

// "scope/key" of an entry of d, as messages name it.
std::string scoped(const core::Dictionary& d, const std::string& key);
// Where the entry `key` of d is; d's own location when it has no such entry.
const core::SourceLocation& whereOf(const core::Dictionary& d, const std::string& key);
// v with 10 significant digits, for messages.
std::string number(double v);
// The FoamFile header of a file gcsph writes into a time folder (version 2.0, ascii,
// dictionary, the time as its location).
void addFoamHeader(core::Dictionary& out, std::string_view object, std::string_view timeName);

}  // namespace gcsph::solids::detail
