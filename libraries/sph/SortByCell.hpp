#pragma once
// sortByCell: the first half of the cell-linked list build (DESIGN.md, Performance
// approach; Cabana_LinkedCellList, DualSPHysics JCellDivGpu): each particle's cell key,
// then a STABLE sort of (key, index) pairs. Stability makes the permutation a function of
// the positions alone (equal keys keep their current order), so two runs, and the CPU and
// CUDA back-ends, give the same order: restarts and back-end comparisons are reproducible.
// Particles already sorted stay where they are within their cell.
#include "parallel/Algorithms.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/CellGrid.hpp"

#include <cstdint>

namespace gcsph::sph {

// On return keys holds the cell keys in ascending (sorted) order and permutation[k] the
// index, in `positions`, of the particle that goes to sorted slot k: the caller reorders
// every particle array by new[k] = old[permutation[k]] (parallel::gather). Throws a
// DomainCheckError, before sorting, if a particle does not bin (DomainCheck.hpp).
// keys and permutation must have positions.size() entries.
// fluidFirst (the particles' kinds; empty: not used): within each cell the fluid particles
// come first, then the others, each in their current order: the sort runs on the key
// 2 cell + (kind != fluid). That is the order of a stable partition (fluid first) followed
// by this stable sort by cell, bit for bit, in one sort instead of a sort and a reorder
// more (sph/FluidSolver.hpp step 1; tests/benchmarks/RESULTS.md 2026-12-25: the partition
// cost 0.17 ms of a 3.3 ms step at 125k particles).
template <class Real>
void sortByCell(const parallel::Exec& exec, const CellGrid<Real>& grid, parallel::Span<const Vec3<Real>> positions,
                parallel::Span<std::uint32_t> keys, parallel::Span<Index> permutation, parallel::Workspace& ws,
                parallel::Span<const particles::ParticleKind> fluidFirst = {});

}  // namespace gcsph::sph
