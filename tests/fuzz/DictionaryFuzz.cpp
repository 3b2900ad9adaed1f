// libFuzzer target of the dictionary parser: any input must either parse or throw a
// gcsph::core::Error (a message for the user); anything else (a crash, a sanitizer report,
// another exception) is a bug. Parsed dictionaries are also written and read back, which
// must give an equal dictionary.
#include "core/Dictionary.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    // No include folder: untrusted text never opens files.
    const gcsph::core::Dictionary d = gcsph::core::Dictionary::parse(text, "fuzz");
    const gcsph::core::Dictionary back = gcsph::core::Dictionary::parse(d.toString(), "written");
    if (!(back == d)) std::abort();  // the writer must round-trip what the reader reads
    for (const auto& k : d.keys()) {
      (void)d.getOrDefault(k, 0.0);
    }
  } catch (const gcsph::core::Error&) {
  }
  return 0;
}
