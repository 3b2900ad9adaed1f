#pragma once
// Workspace: scratch memory for the algorithms of Algorithms.hpp (reductions, scans,
// sorts), in the memory space of one back-end. Each of a few slots is grown on demand and
// never shrunk, so a time loop that calls the same algorithms on the same sizes allocates
// nothing once the first step has run (DESIGN.md, Performance approach).
//
// A Workspace belongs to one caller at a time: the algorithms use its slots freely and
// leave nothing in them that a later call may rely on.
#include "parallel/Backend.hpp"

#include <array>
#include <cstddef>

namespace gcsph::parallel {

class Workspace {
public:
  // Slots an algorithm may hold at the same time (a sort needs keys, values, histograms
  // or CUB's temporary storage).
  static constexpr int slotCount = 4;

  // Allocates nothing until an algorithm asks for scratch.
  explicit Workspace(Backend space);
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
  Workspace(Workspace&& o) noexcept;
  Workspace& operator=(Workspace&& o) noexcept;
  ~Workspace();

  Backend space() const { return space_; }

  // At least `bytes` bytes of scratch in `slot` (0 <= slot < slotCount), aligned to 64
  // bytes (host) or 256 bytes (device). The contents are undefined after a call that
  // grows the slot.
  void* scratch(int slot, std::size_t bytes);
  template <class T> T* scratchAs(int slot, std::size_t count)
  {
    return static_cast<T*>(scratch(slot, count * sizeof(T)));
  }

  // Bytes held over all slots, and how many allocations were made so far: a test (or a
  // solver's log) checks that the latter stays constant once the time loop is warm.
  std::size_t bytesHeld() const;
  long allocationCount() const { return allocations_; }

  // Gives all memory back (the next algorithm allocates again).
  void release() noexcept;

private:
  Backend space_;
  std::array<void*, slotCount> ptr_{};
  std::array<std::size_t, slotCount> bytes_{};
  long allocations_ = 0;
};

} // namespace gcsph::parallel
