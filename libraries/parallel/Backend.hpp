#pragma once
#include <string>
#include <string_view>

namespace gcsph::parallel {

// The execution back-ends. Chosen at run time (controlDict `backend`, `-backend`).
enum class Backend { cpu, cuda };

std::string_view backendName(Backend b);

// True when gcsph was built with the CUDA back-end AND a CUDA device is usable now.
bool cudaAvailable();

// True when gcsph was built with the CUDA back-end (whether or not a device exists).
constexpr bool cudaCompiled()
{
#if defined(GCSPH_HAVE_CUDA)
  return true;
#else
  return false;
#endif
}

// "cpu" | "cuda" | "auto" (cuda when available, else cpu). Throws on anything else,
// and on "cuda" when the back-end is not built or no device is present.
Backend parseBackend(std::string_view name);

// One line describing the device of a back-end for banners: CPU model and thread count,
// or the CUDA device name, compute capability and memory.
std::string describeDevice(Backend b);

}  // namespace gcsph::parallel
