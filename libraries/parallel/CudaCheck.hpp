#pragma once
// Error checking for CUDA runtime calls; only for translation units compiled by nvcc.
#if defined(__CUDACC__)
#include <cuda_runtime.h>

#include <stdexcept>
#include <string>

namespace gcsph::parallel::detail {
[[noreturn]] inline void throwCudaError(cudaError_t err, const char* what, const char* file, int line)
{
  throw std::runtime_error(std::string("CUDA error in ") + what + " (" + file + ":" + std::to_string(line) +
                           "): " + cudaGetErrorName(err) + ": " + cudaGetErrorString(err));
}
}  // namespace gcsph::parallel::detail

#define GCSPH_CUDA_CHECK(call)                                                       \
  do {                                                                               \
    cudaError_t gcsphErr_ = (call);                                                  \
    if (gcsphErr_ != cudaSuccess)                                                    \
      ::gcsph::parallel::detail::throwCudaError(gcsphErr_, #call, __FILE__, __LINE__); \
  } while (0)
#endif
