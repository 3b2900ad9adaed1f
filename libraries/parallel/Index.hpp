#pragma once
#include <cstdint>

namespace gcsph {
// Particle indices and counts. 32 bits: 2^31 particles is far beyond one GPU's memory,
// and 32-bit indices halve the neighbour list's bytes. Sizes that can exceed it
// (neighbour-pair counts) are checked where they are formed.
using Index = std::int32_t;
}  // namespace gcsph
