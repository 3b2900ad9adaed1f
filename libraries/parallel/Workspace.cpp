// Host-side bookkeeping only; the memory comes from DeviceMemory.cpp, so this file needs
// no nvcc.
#include "parallel/Workspace.hpp"

#include "parallel/DeviceMemory.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace gcsph::parallel {

Workspace::Workspace(Backend space) : space_(space) {}

Workspace::Workspace(Workspace&& o) noexcept
    : space_(o.space_), ptr_(o.ptr_), bytes_(o.bytes_), allocations_(o.allocations_)
{
  o.ptr_.fill(nullptr);
  o.bytes_.fill(0);
}

Workspace& Workspace::operator=(Workspace&& o) noexcept
{
  if (this != &o) {
    release();
    space_ = o.space_;
    ptr_ = o.ptr_;
    bytes_ = o.bytes_;
    allocations_ = o.allocations_;
    o.ptr_.fill(nullptr);
    o.bytes_.fill(0);
  }
  return *this;
}

Workspace::~Workspace()
{
  release();
}

void* Workspace::scratch(int slot, std::size_t bytes)
{
  if (slot < 0 || slot >= slotCount)
    throw std::out_of_range("Workspace::scratch: slot " + std::to_string(slot) + " is outside [0, " +
                            std::to_string(slotCount) + ")");
  const auto s = static_cast<std::size_t>(slot);
  if (bytes > bytes_[s] || ptr_[s] == nullptr) {
    // Grow by at least half again, so that slowly growing particle counts (inflow,
    // refilling) reallocate O(log n) times, not every step.
    const std::size_t grown = bytes_[s] + bytes_[s] / 2;
    const std::size_t want = bytes > grown ? bytes : grown;
    void* p = allocateBytes(space_, want);
    freeBytes(space_, ptr_[s]);
    ptr_[s] = p;
    bytes_[s] = want;
    ++allocations_;
  }
  return ptr_[s];
}

std::size_t Workspace::bytesHeld() const
{
  std::size_t total = 0;
  for (std::size_t b : bytes_)
    total += b;
  return total;
}

void Workspace::release() noexcept
{
  for (std::size_t s = 0; s < ptr_.size(); ++s) {
    freeBytes(space_, ptr_[s]);
    ptr_[s] = nullptr;
    bytes_[s] = 0;
  }
}

} // namespace gcsph::parallel
