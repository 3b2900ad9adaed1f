#pragma once
#include "parallel/Backend.hpp"

namespace gcsph::parallel {

// An execution space chosen at run time: where kernels run and where DeviceArrays live.
// Plain value, cheap to copy; holds no resources (the CUDA default stream is used).
struct Exec {
  Backend backend = Backend::cpu;
  int blockSize = 256;  // CUDA threads per block for parallelFor

  static Exec cpu() { return Exec{Backend::cpu}; }
  static Exec cuda() { return Exec{Backend::cuda}; }
  bool onDevice() const { return backend == Backend::cuda; }
};

// Waits until all work queued on exec has finished (no-op on the CPU).
void synchronize(const Exec& exec);

}  // namespace gcsph::parallel
