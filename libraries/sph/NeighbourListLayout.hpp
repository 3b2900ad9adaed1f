#pragma once
// The two layouts of the stored neighbour list (CsrNeighbourView.hpp says what each is),
// and the one a solver takes unless a case says (sphSchemes neighbourList auto).
#include "parallel/Backend.hpp"

namespace gcsph::sph {

enum class NeighbourListLayout { rows, slices };

// Slices on the GPU (a warp's 32 threads read their k-th neighbours from one 128-byte line
// instead of 32 rows; not yet timed on a card), rows on the CPU (one thread walks a whole
// row; slices 4-22 % slower on the development machine's 2 cores, tests/benchmarks/RESULTS.md).
inline NeighbourListLayout defaultNeighbourListLayout(parallel::Backend backend)
{
  return backend == parallel::Backend::cuda ? NeighbourListLayout::slices : NeighbourListLayout::rows;
}

}  // namespace gcsph::sph
