#pragma once
// NeighbourSearch<Real>: the neighbour search of one particle set, as the time loop uses it.
//
//   NeighbourSearch<double> search(exec, box, R);          // R = kappa h (NUMERICS.md)
//   auto perm = search.sort(positions);                    // bin + stable sort by cell
//   store.reorder(exec, perm);                             // caller: new[k] = old[perm[k]]
//   auto walk = search.cellWalk(store.positions());        // a neighbour view, or:
//   search.buildCsr(store.positions());                    // stored list for this step
//   auto csr = search.csr(store.positions());              // a neighbour view
//
// Re-sorting: the caller may sort every step. With skinFraction > 0, reach cells are at
// least R (1 + skinFraction) wide (CellGrid.hpp) and needsResort(positions) says whether any particle has
// moved more than half the skin (cell size - R) since the last sort (minimum image): if
// not, every pair within R is still in the cells around each particle's sort-time cell
// (two particles closing in on each other by at most skin/2 each), so cellWalk and
// buildCsr stay exact without a new sort. With skinFraction = 0 any motion asks for a sort.
//
// All arrays live in the memory space of exec and are kept between calls (resized, never
// shrunk), so a warm search allocates nothing.
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/CellGrid.hpp"
#include "sph/CellList.hpp"
#include "sph/CellWalkView.hpp"
#include "sph/CsrNeighbourList.hpp"
#include "sph/CsrNeighbourView.hpp"
#include "sph/PeriodicBox.hpp"

namespace gcsph::sph {

template <class Real>
class NeighbourSearch {
public:
  // cellsPerSupport: CellGrid's reach (cells of R (1 + skinFraction) / reach); 2 by
  // default: half-width cells, whose culled walk reads 2.5 instead of 4.9 support volumes
  // of candidates (CellGrid.hpp). Throws core::Error for a bad box, radius or reach
  // (CellGrid::make).
  // layout: of the stored list (CsrNeighbourView.hpp: rows or slices; the same neighbours).
  NeighbourSearch(const parallel::Exec& exec, const PeriodicBox<Real>& box, Real supportRadius,
                  Real skinFraction = Real(0), int cellsPerSupport = defaultCellsPerSupport,
                  NeighbourListLayout layout = NeighbourListLayout::rows);

  // Bins and stable-sorts the particles at `positions` (current order). Returns the
  // permutation (permutation[k] = current index of the particle for sorted slot k), valid
  // until the next sort. Throws DomainCheckError for particles outside the domain or with
  // non-finite positions (indices refer to `positions`). fluidFirst (the kinds, optional):
  // within a cell the fluid first, each group in its current order (SortByCell.hpp).
  parallel::Span<const Index> sort(parallel::Span<const Vec3<Real>> positions,
                                   parallel::Span<const particles::ParticleKind> fluidFirst = {});

  // True when no sort was made yet, the particle count changed, or a particle moved more
  // than skin/2 since the last sort. sortedPositions: current positions in sorted order.
  bool needsResort(parallel::Span<const Vec3<Real>> sortedPositions);
  // The largest distance a particle moved since the last sort (minimum image), +inf when
  // none was made, the count changed or a position is not finite. sortedPositions as above.
  Real maxDisplacementSinceSort(parallel::Span<const Vec3<Real>> sortedPositions);

  // The cell walk over the sorted positions.
  CellWalkView<Real> cellWalk(parallel::Span<const Vec3<Real>> sortedPositions) const;

  // Builds the stored list from the sorted positions (count, scan, fill) and returns it.
  // specialise: CsrNeighbourList::build's (false: the general walk whatever the box).
  const CsrNeighbourList<Real>& buildCsr(parallel::Span<const Vec3<Real>> sortedPositions, bool specialise = true);
  // A view of the stored list; sortedPositions must be those buildCsr was given.
  CsrNeighbourView<Real> csr(parallel::Span<const Vec3<Real>> sortedPositions) const;

  const CellGrid<Real>& grid() const { return cells_.grid(); }
  const CellList<Real>& cellList() const { return cells_; }
  const CsrNeighbourList<Real>& csrList() const { return csr_; }
  parallel::Span<const Index> permutation() const { return cells_.permutation(); }
  const parallel::Exec& exec() const { return exec_; }
  parallel::Workspace& workspace() { return ws_; }

private:
  // The largest squared motion since the last sort (minimum image); +inf for a non-finite
  // position, when no sort was made or when the count changed. One reduction for the two queries above.
  Real maxMove2(parallel::Span<const Vec3<Real>> sortedPositions);

  parallel::Exec exec_;
  parallel::Workspace ws_;
  CellList<Real> cells_;
  CsrNeighbourList<Real> csr_;
  parallel::DeviceArray<Vec3<Real>> atSort_;  // sorted positions at the last sort
  bool sorted_ = false;
};

}  // namespace gcsph::sph
