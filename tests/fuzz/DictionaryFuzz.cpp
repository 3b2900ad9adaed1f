// libFuzzer target of the dictionary parser: any input must either parse or throw a
// gcsph::core::Error (a message for the user); anything else (a crash, a sanitizer report,
// another exception) is a bug. Parsed dictionaries (up to 1e5 values) are also written and
// read back, which must give an equal dictionary.
#include "core/Dictionary.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace {

// The round trip of a dictionary expanded to millions of values (N{v} up to the parser's
// limit) takes seconds and gigabytes under the sanitizers and adds nothing the small ones do
// not test: such a dictionary is parsed, not written back.
constexpr std::size_t roundTripLimit = 100'000;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    // No include folder: untrusted text never opens files.
    const gcsph::core::Dictionary d = gcsph::core::Dictionary::parse(text, "fuzz");
    if (gcsph::core::countValues(d) > roundTripLimit) return 0;
    const gcsph::core::Dictionary back = gcsph::core::Dictionary::parse(d.toString(), "written");
    if (!(back == d)) std::abort();  // the writer must round-trip what the reader reads
    for (const auto& k : d.keys()) {
      (void)d.getOrDefault(k, 0.0);
    }
  } catch (const gcsph::core::Error&) {
  }
  return 0;
}
