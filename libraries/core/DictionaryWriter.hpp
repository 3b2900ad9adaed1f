#pragma once
// Writes dictionaries in OpenFOAM layout: banner, FoamFile header, keywords padded to
// 16 columns, 4-space indent, long lists one element a line with their length first.
// What it writes reads back to an equal Dictionary (parse(write(d)) == d).
#include "core/DictionaryItem.hpp"

#include <string>
#include <vector>

namespace gcsph::core {

class Dictionary;

// A value on one line: `1.5`, `word`, `"a string"`, `(0 1 2)`.
std::string formatValue(const std::vector<DictionaryItem>& items);

// The entries of `dict` (not its header), each line indented by 4 * `indentLevel`.
std::string writeEntries(const Dictionary& dict, int indentLevel);

// A whole file: banner, the FoamFile header (the dictionary's own, else a generated one
// with `objectName`), the entries and the closing rule.
std::string writeDictionary(const Dictionary& dict, const std::string& objectName);

}  // namespace gcsph::core
