#pragma once
// parallelFor(exec, n, f): runs f(i) for i in [0, n) on the execution space of exec.
// The CPU path is an OpenMP loop; the CUDA path launches one thread per index. f must be
// a GCSPH_HD functor or lambda capturing plain views by value (DESIGN.md, STYLE.md).
//
// The CUDA path exists only in translation units compiled by nvcc (KERNEL_SOURCES in
// CMake). Calling it with a CUDA Exec from a host-only translation unit throws: that is a
// build-configuration bug, reported as such.
#include "parallel/Exec.hpp"
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"

#if defined(__CUDACC__)
#include "parallel/CudaCheck.hpp"
#endif

namespace gcsph::parallel {

namespace detail {
[[noreturn]] void throwNoCudaInThisUnit(const char* what);

#if defined(__CUDACC__)
template <class F>
__global__ void parallelForKernel(Index n, F f)
{
  const Index i = static_cast<Index>(blockIdx.x) * static_cast<Index>(blockDim.x) + static_cast<Index>(threadIdx.x);
  if (i < n) f(i);
}
#endif
}  // namespace detail

template <class F>
void parallelFor(const Exec& exec, Index n, F f)
{
  if (n <= 0) return;
  if (exec.backend == Backend::cuda) {
#if defined(__CUDACC__)
    const int block = exec.blockSize;
    const unsigned grid = static_cast<unsigned>((static_cast<long long>(n) + block - 1) / block);
    detail::parallelForKernel<<<grid, block>>>(n, f);
    GCSPH_CUDA_CHECK(cudaGetLastError());
#else
    detail::throwNoCudaInThisUnit("parallelFor");
#endif
  } else {
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) f(i);
  }
}

}  // namespace gcsph::parallel
