#pragma once
// CellList<Real>: the cell-linked list (Cabana_LinkedCellList style): particles sorted by
// cell (SortByCell.hpp), and per cell the range [cellStart[c], cellStart[c+1]) of the
// sorted order holding its particles, found by a count (atomic adds of 1 per particle)
// and an exclusive scan. The list owns only keys, permutation and offsets: the caller
// reorders the particle arrays by permutation() and hands the sorted positions to view().
// Arrays are resized, never reallocated once warm (DeviceArray keeps its capacity).
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/CellGrid.hpp"
#include "sph/CellWalkView.hpp"

#include <cstdint>

namespace gcsph::sph {

template <class Real>
class CellList {
public:
  CellList(parallel::Backend space, const CellGrid<Real>& grid);

  // Bins and sorts the particles at `positions` (any order). Throws DomainCheckError when
  // a particle does not bin; the list is then left empty. fluidFirst: SortByCell.hpp.
  void build(const parallel::Exec& exec, parallel::Span<const Vec3<Real>> positions, parallel::Workspace& ws,
             parallel::Span<const particles::ParticleKind> fluidFirst = {});

  const CellGrid<Real>& grid() const { return grid_; }
  Index size() const { return permutation_.size(); }
  // permutation()[k]: index (in the positions given to build) of the particle at sorted slot k.
  parallel::Span<const Index> permutation() const { return permutation_.view(); }
  // Cell key of each sorted particle, ascending.
  parallel::Span<const std::uint32_t> sortedKeys() const { return keys_.view(); }
  // cellCount() + 1 offsets (empty before the first build).
  parallel::Span<const Index> cellStart() const { return cellStart_.view(); }

  // The cell walk (CellWalkView.hpp) over positions in sorted order (size() entries). Throws
  // std::invalid_argument on a size mismatch.
  CellWalkView<Real> view(parallel::Span<const Vec3<Real>> sortedPositions) const;

private:
  CellGrid<Real> grid_;
  parallel::DeviceArray<std::uint32_t> keys_;
  parallel::DeviceArray<Index> permutation_;
  parallel::DeviceArray<Index> cellStart_;
};

}  // namespace gcsph::sph
