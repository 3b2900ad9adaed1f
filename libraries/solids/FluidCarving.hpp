#pragma once
// Carving the bodies out of the initial fluid lattice (gcsphFillFluid; NUMERICS.md 2.6,
// "Fluid particles must never end up inside a wall or a solid").
//
// The gap: a fluid particle is removed when its signed distance to a body's surface is
// below delta0/2 (less 1e-9 delta0 of round-off, so that a lattice site exactly delta0/2
// from a flat face stays). delta0/2 is the gap the fill keeps at the domain walls (the
// first lattice layer lies delta0/2 from each wall, BoxLattice.hpp), so a fluid particle
// is never closer to a solid-surface particle layer than to a wall layer, and a body
// surface on a lattice plane keeps the fluid layer half a spacing off, as a wall does.
#include "parallel/Vec3.hpp"
#include "solids/PlacedBody.hpp"

#include <cstddef>
#include <vector>

namespace gcsph::solids {

struct FluidCarving {
  std::vector<bool> keep;                  // per fluid particle
  std::vector<std::size_t> removedByBody;  // per body; a particle near two bodies counts for the first
  std::size_t removed() const;
};

// The fluid gap of a lattice of spacing delta0: delta0 / 2.
inline double fluidGap(double delta0)
{
  return 0.5 * delta0;
}

// Which of `positions` (world) stay: those at a signed distance >= gap from every body.
// Broad phase per body: its world box widened by the gap.
FluidCarving carveFluid(const std::vector<Vec3d>& positions, const std::vector<PlacedBody>& bodies, double gap);

}  // namespace gcsph::solids
