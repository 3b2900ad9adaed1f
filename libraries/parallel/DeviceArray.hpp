#pragma once
// DeviceArray<T>: an owning array of trivially copyable T in the memory space of an
// execution space (host memory for the CPU back-end, device memory for CUDA). Kernels get
// it as a Span (view()). Data crosses to the host only through copyToHost/copyFromHost.
#include "parallel/CopyStream.hpp"
#include "parallel/DeviceMemory.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace gcsph::parallel {

template <class T>
class DeviceArray {
  static_assert(std::is_trivially_copyable_v<T>, "DeviceArray holds trivially copyable types only");

public:
  DeviceArray() = default;
  explicit DeviceArray(Backend space, Index n = 0) : space_(space) { resize(n); }
  DeviceArray(const Exec& exec, Index n) : DeviceArray(exec.backend, n) {}
  DeviceArray(Backend space, const std::vector<T>& host) : space_(space) { copyFromHost(host); }

  DeviceArray(const DeviceArray& o) : space_(o.space_)
  {
    resize(o.n_);
    copyBytes(space_, ptr_, o.space_, o.ptr_, bytes());
  }
  DeviceArray& operator=(const DeviceArray& o)
  {
    if (this != &o) {
      DeviceArray tmp(o);
      swap(tmp);
    }
    return *this;
  }
  DeviceArray(DeviceArray&& o) noexcept { swap(o); }
  DeviceArray& operator=(DeviceArray&& o) noexcept
  {
    swap(o);
    return *this;
  }
  ~DeviceArray() { release(); }

  void swap(DeviceArray& o) noexcept
  {
    std::swap(space_, o.space_);
    std::swap(ptr_, o.ptr_);
    std::swap(n_, o.n_);
    std::swap(capacity_, o.capacity_);
  }

  Backend space() const { return space_; }
  Index size() const { return n_; }
  bool empty() const { return n_ == 0; }
  std::size_t bytes() const { return static_cast<std::size_t>(n_) * sizeof(T); }
  T* data() { return ptr_; }
  const T* data() const { return ptr_; }

  Span<T> view() { return Span<T>{ptr_, n_}; }
  Span<const T> view() const { return Span<const T>{ptr_, n_}; }
  Span<const T> cview() const { return Span<const T>{ptr_, n_}; }

  // Resizes; keeps the first min(old, new) entries. New entries are uninitialised.
  // Never shrinks the allocation, so a time loop that resizes to a size seen before
  // allocates nothing.
  void resize(Index n)
  {
    if (n < 0) throw std::invalid_argument("DeviceArray::resize: negative size " + std::to_string(n));
    if (n > capacity_) {
      T* p = static_cast<T*>(allocateBytes(space_, static_cast<std::size_t>(n) * sizeof(T)));
      if (ptr_ != nullptr) {
        copyBytes(space_, p, space_, ptr_, bytes());
        freeBytes(space_, ptr_);
      }
      ptr_ = p;
      capacity_ = n;
    }
    n_ = n;
  }

  // For an array refilled whole after each resize, whose size drifts from call to call (a
  // neighbour list's pairs): the old entries are not kept, and an allocation that must
  // grow gets 1/8 headroom, so that a count creeping up (particles clustering) reallocates
  // once per 12.5 % of growth, not at every new maximum (no allocation in the time loop,
  // issue 7: on the GPU each one is a cudaMalloc, a cudaFree and a synchronisation).
  void resizeForRefill(Index n)
  {
    if (n < 0) throw std::invalid_argument("DeviceArray::resizeForRefill: negative size " + std::to_string(n));
    if (n > capacity_) {
      // 1/8 more, but no headroom past the Index range (computed wide: no signed overflow).
      const Index grown = static_cast<Index>(
          std::min<std::int64_t>(std::int64_t(n) + n / 8, std::numeric_limits<Index>::max()));
      T* p = static_cast<T*>(allocateBytes(space_, static_cast<std::size_t>(grown) * sizeof(T)));
      release();
      ptr_ = p;
      capacity_ = grown;
    }
    n_ = n;
  }
  Index capacity() const { return capacity_; }

  void release() noexcept
  {
    if (ptr_ != nullptr) freeBytes(space_, ptr_);
    ptr_ = nullptr;
    n_ = capacity_ = 0;
  }

  // Sets every byte to zero.
  void zero() { fillBytes(space_, ptr_, 0, bytes()); }

  void copyFromHost(const std::vector<T>& host)
  {
    resize(static_cast<Index>(host.size()));
    copyBytes(space_, ptr_, Backend::cpu, host.data(), bytes());
  }
  void copyToHost(std::vector<T>& host) const
  {
    host.resize(static_cast<std::size_t>(n_));
    copyBytes(Backend::cpu, host.data(), space_, ptr_, bytes());
  }
  std::vector<T> toHost() const
  {
    std::vector<T> h;
    copyToHost(h);
    return h;
  }
  // Copies the contents of src (any memory space, same size after resize) into this array.
  void assign(const DeviceArray& src)
  {
    resize(src.n_);
    copyBytes(space_, ptr_, src.space_, src.ptr_, bytes());
  }
  // The same, the copy queued on `stream` (ordered after its last follow(); src must stay
  // unchanged until stream.synchronize()). Resizing may allocate: size it beforehand.
  void assign(const DeviceArray& src, CopyStream& stream)
  {
    resize(src.n_);
    stream.copy(space_, ptr_, src.space_, src.ptr_, bytes());
  }

private:
  Backend space_ = Backend::cpu;
  T* ptr_ = nullptr;
  Index n_ = 0;
  Index capacity_ = 0;
};

}  // namespace gcsph::parallel
