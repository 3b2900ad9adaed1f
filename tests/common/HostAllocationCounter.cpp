// The aligned_alloc interposer of HostAllocationCounter.hpp: counts, then calls the C
// library's own (looked up once with dlsym(RTLD_NEXT), which does not call aligned_alloc).
#include "HostAllocationCounter.hpp"

#include <atomic>
#include <cstddef>
#include <dlfcn.h>

namespace {
// Test-process state, by necessity: an interposed C function has no object to live in.
std::atomic<long> allocations{0};
}  // namespace

extern "C" void* aligned_alloc(std::size_t alignment, std::size_t size)
{
  using Real = void* (*)(std::size_t, std::size_t);
  static const Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "aligned_alloc"));
  allocations.fetch_add(1, std::memory_order_relaxed);
  return real(alignment, size);
}

namespace gcsph::test {

long hostAllocations()
{
  return allocations.load(std::memory_order_relaxed);
}

}  // namespace gcsph::test
