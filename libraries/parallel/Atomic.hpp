#pragma once
// atomicAdd(addr, v): *addr += v atomically, returning the old value, on the host (OpenMP
// threads, through std::atomic_ref) and on the device (CUDA's atomicAdd). For scatter
// kernels such as cell counting (count per cell before the exclusive scan). Relaxed
// ordering: the result is read only after the kernel (or parallelFor) has finished.
//
// Floating-point atomic sums are NOT deterministic (the order of additions varies); use
// them only where the result is an integer or where a reduction cannot be used.
#include "parallel/Macros.hpp"

#include <cstdint>
#include <type_traits>

#if !GCSPH_DEVICE_PASS
#include <atomic>
#endif

namespace gcsph::parallel {

template <class T> GCSPH_HD GCSPH_FORCEINLINE T atomicAdd(T* addr, T v)
{
  static_assert(std::is_same_v<T, std::int32_t> || std::is_same_v<T, std::uint32_t> || std::is_same_v<T, float> ||
                    std::is_same_v<T, double>,
                "gcsph::parallel::atomicAdd supports int32, uint32, float and double");
#if GCSPH_DEVICE_PASS
  return ::atomicAdd(addr, v);
#else
  return std::atomic_ref<T>(*addr).fetch_add(v, std::memory_order_relaxed);
#endif
}

} // namespace gcsph::parallel
