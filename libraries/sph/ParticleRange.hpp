#pragma once
// ParticleRange: the contiguous index range [begin, end) a pass processes. The caller
// decides (all particles, the fluid only, one body's surface particles): particle kinds
// are contiguous ranges of the sorted store (DESIGN.md, Neighbours and data).
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"

namespace gcsph::sph {

struct ParticleRange {
  Index begin = 0;
  Index end = 0;

  GCSPH_HD constexpr Index size() const { return end > begin ? end - begin : 0; }
  static constexpr ParticleRange all(Index n) { return ParticleRange{0, n}; }
};

}  // namespace gcsph::sph
