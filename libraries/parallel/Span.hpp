#pragma once
// Span<T>: a non-owning view (pointer + size) of an array in one memory space, captured
// by value in kernels. It carries no memory-space tag: a view of device memory must
// only be dereferenced by kernels running on the device.
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"

#include <type_traits>

namespace gcsph::parallel {

template <class T> struct Span {
  T* ptr = nullptr;
  Index n = 0;

  GCSPH_HD T& operator[](Index i) const { return ptr[i]; }
  GCSPH_HD T* data() const { return ptr; }
  GCSPH_HD Index size() const { return n; }
  GCSPH_HD bool empty() const { return n == 0; }
  GCSPH_HD T* begin() const { return ptr; }
  GCSPH_HD T* end() const { return ptr + n; }
  // A read-only view of the same memory (only for Span<non-const T>: a conversion of
  // Span<const T> to itself would be dead code, which nvcc warns about).
  template <class U = T>
  requires(!std::is_const_v<U>) GCSPH_HD operator Span<const U>() const { return Span<const U>{ptr, n}; }
};

} // namespace gcsph::parallel
