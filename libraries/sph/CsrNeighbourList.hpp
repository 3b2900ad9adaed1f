#pragma once
// CsrNeighbourList<Real>: the neighbour list of every particle, stored once per step and
// reused by all the passes of the step (DESIGN.md, Performance approach). Built in two
// passes over a cell walk: count each particle's neighbours, exclusive scan to offsets,
// fill. Indices are ascending per particle because the cell walk yields them so
// (CellWalkView.hpp). Offsets are int32: a list of more than 2^31 - 1 pairs is refused
// with an Error (the total is summed in 64 bits first). Arrays are kept and resized, so a
// warm list allocates nothing unless the pair count grows past its previous maximum (and
// the indices grow with 1/8 headroom). Two layouts (CsrNeighbourView.hpp): rows (CSR) or
// slices (sliced ELL, 32 particles a slice: coalesced reads and writes on the GPU), the
// same neighbours in the same order.
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/CellWalkView.hpp"
#include "sph/CsrNeighbourView.hpp"
#include "sph/PeriodicBox.hpp"

#include <cstdint>
#include <vector>

namespace gcsph::sph {

template <class Real>
class CsrNeighbourList {
public:
  explicit CsrNeighbourList(parallel::Backend space, NeighbourListLayout layout = NeighbourListLayout::rows);

  // The list of the particles (and positions) of `walk`. Throws core::Error when the
  // pairs would overflow int32 offsets. specialise: a box without periodic axes walks
  // without the minimum image (CellWalkView<Real, false>: the same list); false, the
  // general walk whatever the box (the general path of the benchmarks).
  void build(const parallel::Exec& exec, const CellWalkView<Real>& walk, parallel::Workspace& ws,
             bool specialise = true);

  // total as an int32 pair count, or a core::Error when it exceeds 2^31 - 1.
  static Index checkedPairCount(std::int64_t total, Index particles);

  Index size() const { return size_; }
  NeighbourListLayout layout() const { return layout_; }
  Index pairCount() const { return pairs_; }  // ordered pairs (i, j): each pair counts twice
  // Entries of indices(): pairCount() for rows; with the slices' padding for slices.
  Index entryCount() const { return indices_.size(); }
  parallel::Span<const Index> offsets() const { return offsets_.view(); }
  parallel::Span<const Index> indices() const { return indices_.view(); }
  parallel::Span<const Index> counts() const { return counts_.view(); }  // slices only
  // Each particle's neighbour count, on the host (gcsphCheckParticles' statistics).
  std::vector<Index> neighbourCounts() const;

  // A view reading `sortedPositions` (the positions the list was built from). Throws
  // std::invalid_argument on a size mismatch.
  CsrNeighbourView<Real> view(parallel::Span<const Vec3<Real>> sortedPositions) const;

private:
  template <class Walk>
  void buildWith(const parallel::Exec& exec, const Walk& walk, parallel::Workspace& ws);

  PeriodicBox<Real> box_{};
  NeighbourListLayout layout_;
  parallel::DeviceArray<Index> offsets_;
  parallel::DeviceArray<Index> indices_;
  parallel::DeviceArray<Index> counts_;  // slices: per particle
  Index size_ = 0;
  Index pairs_ = 0;
};

}  // namespace gcsph::sph
