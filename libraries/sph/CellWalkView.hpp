#pragma once
// CellWalkView<Real>: a neighbour view (the neighbour-view contract, see
// CsrNeighbourView.hpp) that walks the cells around a particle of a cell-linked list
// (CellList.hpp) instead of reading a stored list. Trivially copyable; captured by value
// in kernels.
//
// Positions are in SORTED order (the caller reordered them by the list's permutation).
// A particle's cell is the one it was binned into at the last sort (keys[i]), not one
// recomputed from its current position: with cells wider than R by a skin, a particle may
// move up to skin/2 between sorts and every pair within R is still found
// (NeighbourSearch::needsResort).
//
// Which cells: the (2 reach + 1)^3 block around the particle's cell (CellGrid::reach,
// neighbourCells), less the cells that lie farther than R from the particle: per axis the
// gap between the particle and the cell's slab, less the grid's cullMargin (half the skin:
// a neighbour may have left its cell by that much since the sort; and a rounding
// allowance), summed in squares over the three axes. A periodic axis with fewer than
// 2 reach + 1 cells culls nothing along it.
//
// Order: cells in increasing linear index (z, then y, then x ascending, each axis's cells
// deduplicated for periodic axes of fewer than 2 reach + 1 cells), and within a cell in
// sorted order. Because sorted order IS ascending key order, j comes out in ascending
// sorted-array index, the same order as the CSR list. Runs of cells adjacent along x are
// contiguous in the sorted arrays and are read as one range.
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/CellGrid.hpp"

#include <cstdint>
#include <stdexcept>

namespace gcsph::sph {

// AnyPeriodic: as CsrNeighbourView's (false: a box without periodic axes, no minimum image
// in the candidate loop; withoutPeriodicAxes()).
template <class Real, bool AnyPeriodic = true>
struct CellWalkView {
  static constexpr bool anyPeriodic = AnyPeriodic;
  CellGrid<Real> grid{};
  parallel::Span<const Vec3<Real>> positions{};  // sorted order
  parallel::Span<const std::uint32_t> keys{};    // cell of each sorted particle, ascending
  parallel::Span<const Index> cellStart{};       // cellCount + 1 offsets into the sorted arrays
  Real radius2 = 0;                              // R^2

  GCSPH_HD Index size() const { return positions.size(); }

  CellWalkView<Real, false> withoutPeriodicAxes() const
  {
    if (grid.box.anyPeriodic())
      throw std::logic_error("CellWalkView::withoutPeriodicAxes: the box has a periodic axis; use the general view");
    return CellWalkView<Real, false>{grid, positions, keys, cellStart, radius2};
  }

  // f(j, rij, r2) for every j != i with r2 = |rij|^2 < R^2, rij = x_i - x_j (minimum image).
  template <class F>
  GCSPH_HD void forEachNeighbour(Index i, F&& f) const
  {
    int c[3];
    grid.split(keys[i], c);
    walk(c, positions[i], i, f);
  }

  // f(j, x - x_j, r2) for every particle j with r2 < R^2. A non-finite x has no neighbours;
  // x may lie outside the grid (its nearest cells are walked).
  template <class F>
  GCSPH_HD void forEachNeighbourOfPoint(const Vec3<Real>& x, F&& f) const
  {
    int c[3];
    for (int k = 0; k < 3; ++k) {
      if (!(x[k] - x[k] == Real(0))) return;
      c[k] = grid.coordinate(k, x[k]);
    }
    walk(c, x, Index(-1), f);
  }

private:
  // The gap along axis k between x (at t past the lower face of its cell c) and the cell
  // at `offset` from c, less the cull margin; 0 when it cannot be told (offsetUnknown).
  GCSPH_HD Real gap(int k, Real t, int offset) const
  {
    if (offset == CellGrid<Real>::offsetUnknown) return Real(0);
    const Real a = grid.cellSize[k];
    const Real lo = Real(offset) * a;
    Real g = lo - t;
    if (t - (lo + a) > g) g = t - (lo + a);
    g -= grid.cullMargin[k];
    return g > Real(0) ? g : Real(0);
  }

  template <class F>
  GCSPH_HD void walk(const int c[3], const Vec3<Real>& x, Index self, F& f) const
  {
    if (cellStart.size() == 0) return;  // no particles: the list was never filled
    constexpr int m = CellGrid<Real>::maxNeighbourCells;
    int cx[m], cy[m], cz[m], ox[m], oy[m], oz[m];
    const int nx = grid.neighbourCells(0, c[0], cx, ox);
    const int ny = grid.neighbourCells(1, c[1], cy, oy);
    const int nz = grid.neighbourCells(2, c[2], cz, oz);
    // x's place in its cell per axis (minimum image on periodic axes: x may have wrapped
    // since the sort that put it in c).
    Real t[3];
    for (int k = 0; k < 3; ++k) {
      Real d = x[k] - (grid.origin[k] + Real(c[k]) * grid.cellSize[k]);
      if (AnyPeriodic && grid.box.periodic[k]) {
        const Real l = grid.box.length[k];
        if (d > Real(0.5) * l) d -= l;
        if (d < Real(-0.5) * l) d += l;
      }
      t[k] = d;
    }
    const Real r2 = radius2;
    for (int a = 0; a < nz; ++a) {
      const Real gz = gap(2, t[2], oz[a]);
      const Real gz2 = gz * gz;
      if (gz2 >= r2) continue;
      for (int b = 0; b < ny; ++b) {
        const Real gy = gap(1, t[1], oy[b]);
        const Real gyz2 = gz2 + gy * gy;
        if (gyz2 >= r2) continue;
        int e = 0;
        while (e < nx) {
          const Real ge = gap(0, t[0], ox[e]);
          if (gyz2 + ge * ge >= r2) {
            ++e;
            continue;
          }
          // One contiguous range for a run of x-adjacent cells within reach.
          int last = e;
          while (last + 1 < nx && cx[last + 1] == cx[last] + 1) {
            const Real gl = gap(0, t[0], ox[last + 1]);
            if (gyz2 + gl * gl >= r2) break;
            ++last;
          }
          const Index begin = cellStart[static_cast<Index>(grid.linear(cx[e], cy[b], cz[a]))];
          const Index end = cellStart[static_cast<Index>(grid.linear(cx[last], cy[b], cz[a])) + 1];
          for (Index j = begin; j < end; ++j) {
            if (j == self) continue;
            Vec3<Real> rij = x - positions[j];
            if constexpr (AnyPeriodic) rij = grid.box.minimumImage(rij);
            const Real rr = norm2(rij);
            if (rr < radius2) f(j, rij, rr);
          }
          e = last + 1;
        }
      }
    }
  }
};

}  // namespace gcsph::sph
