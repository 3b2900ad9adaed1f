#pragma once
// CellGrid<Real>: the uniform grid of the cell-linked list (DESIGN.md, Performance
// approach). With `reach` cells per support radius (1, 2 or 3), reach cells along an axis
// are at least R (1 + skin fraction) wide, so every neighbour of a particle lies in the
// (2 reach + 1)^3 block of cells around its own. reach 1 is the classic 27-cell walk; with
// reach 2 the cells are half as wide and a walk that leaves out the cells beyond R
// (CellWalkView, cullMargin) looks at 2.5 times the support sphere's volume instead of
// 6.4 times (a Monte Carlo estimate over the particle's place in its cell; 4.9 times with
// the same culling at reach 1).
//
// Per axis, with the target cell size a = R (1 + skin fraction) / reach:
// - periodic: the cells tile the length exactly, n = floor(L / a) cells of size L / n >= a;
//   cell 0 starts at the box's lower corner. L < 2R is refused: a particle would then see
//   two images of one neighbour, which a minimum-image search cannot represent.
// - non-periodic: cells of size a starting reach cells below the box and ending at least
//   reach cells above it (n = ceil(L / a) + 2 reach), so boundary particles slightly
//   outside the box (up to R (1 + skin fraction), whatever the reach) still bin. Anything
//   beyond that margin is outside the domain.
//
// Cell keys are linear indices c = cx + nx (cy + ny cz) (uint32). A position outside the
// grid on a non-periodic axis, or non-finite, gets invalidKey.
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Vec3.hpp"
#include "sph/PeriodicBox.hpp"

#include <cmath>
#include <cstdint>

namespace gcsph::sph {

// The cells per support radius (CellGrid::reach) of the solver and the utilities unless a
// case says otherwise (sphSchemes neighbourCellsPerSupport); 1 to CellGrid::maxReach.
inline constexpr int defaultCellsPerSupport = 2;
inline constexpr int maxCellsPerSupport = 3;

template <class Real>
struct CellGrid {
  static constexpr std::uint32_t invalidKey = 0xffffffffu;
  static constexpr int maxReach = maxCellsPerSupport;
  static constexpr int maxNeighbourCells = 2 * maxReach + 1;  // per axis

  PeriodicBox<Real> box{};
  Vec3<Real> origin{};       // lower corner of cell (0,0,0)
  Vec3<Real> cellSize{};     // per axis, >= target size
  Vec3<Real> invCellSize{};  // 1 / cellSize
  int dims[3] = {0, 0, 0};   // cells per axis
  Real supportRadius = 0;
  int reach = 1;             // cells per support radius: the walk spans c - reach .. c + reach
  // Per axis, what a walk subtracts from a cell's distance before leaving it out: half the
  // skin (a neighbour may have moved that far out of its cell since the sort) and a
  // rounding allowance (1e-3 of a cell and 16 ulps of the grid's extent), so that the
  // culling never drops a pair the distance test r^2 < R^2 would keep.
  Real cullMargin[3] = {0, 0, 0};

  // Builds the grid for a box and support radius R; reach cells are at least
  // R (1 + skinFraction) wide. Throws core::Error on a non-positive R, a negative or
  // non-finite box, a periodic length < R, a reach outside 1..maxReach, or a grid with
  // more than 2^31 - 2 cells.
  static CellGrid make(const PeriodicBox<Real>& box, Real supportRadius, Real skinFraction = Real(0), int reach = 1);

  GCSPH_HD Index cellCount() const { return Index(dims[0]) * Index(dims[1]) * Index(dims[2]); }

  // The slack between reach of the smallest cells and R: how far particles may move, in
  // total between two of them, before the cell list misses a pair
  // (NeighbourSearch::needsResort).
  GCSPH_HD Real skin() const
  {
    Real s = cellSize[0];
    if (cellSize[1] < s) s = cellSize[1];
    if (cellSize[2] < s) s = cellSize[2];
    return Real(reach) * s - supportRadius;
  }

  // Cell coordinate of x along axis k. Periodic axes: wrapped into [0, n). Non-periodic
  // axes: may be < 0 or >= n (outside the grid), clamped to [-1, n] so that a far-away or
  // infinite point cannot overflow the int. NaN gives -1.
  GCSPH_HD int coordinate(int k, Real xk) const
  {
    const int n = dims[k];
    Real t = (xk - origin[k]) * invCellSize[k];
    if (!(t == t)) return -1;  // NaN
    if (box.periodic[k]) {
      if (!(t > Real(-1e30) && t < Real(1e30))) return -1;
      t -= Real(n) * std::floor(t / Real(n));
      int c = static_cast<int>(t);
      if (c >= n) c = n - 1;  // t rounded up to n
      if (c < 0) c = 0;
      return c;
    }
    if (t < Real(0)) return -1;
    if (t >= Real(n)) return n;
    const int c = static_cast<int>(t);
    return c < n ? c : n - 1;
  }

  // The linear key of the cell holding x, or invalidKey when x is outside the grid on a
  // non-periodic axis or not finite (NaN or infinite on any axis).
  GCSPH_HD std::uint32_t key(const Vec3<Real>& x) const
  {
    int c[3];
    for (int k = 0; k < 3; ++k) {
      if (!(x[k] - x[k] == Real(0))) return invalidKey;  // NaN or +-inf
      c[k] = coordinate(k, x[k]);
      if (c[k] < 0 || c[k] >= dims[k]) return invalidKey;
    }
    return linear(c[0], c[1], c[2]);
  }

  GCSPH_HD std::uint32_t linear(int cx, int cy, int cz) const
  {
    return static_cast<std::uint32_t>(cx) +
           static_cast<std::uint32_t>(dims[0]) *
               (static_cast<std::uint32_t>(cy) + static_cast<std::uint32_t>(dims[1]) * static_cast<std::uint32_t>(cz));
  }

  // The inverse of linear().
  GCSPH_HD void split(std::uint32_t key, int c[3]) const
  {
    const std::uint32_t nx = static_cast<std::uint32_t>(dims[0]);
    const std::uint32_t ny = static_cast<std::uint32_t>(dims[1]);
    c[0] = static_cast<int>(key % nx);
    c[1] = static_cast<int>((key / nx) % ny);
    c[2] = static_cast<int>(key / (nx * ny));
  }

  // The cells along axis k whose particles can be within R of a point in cell c,
  // ascending and without repeats; returns how many (1 to 2 reach + 1). offset[m] is
  // cell[m]'s place relative to c (cell[m] = c + offset[m], modulo n on a periodic axis),
  // or offsetUnknown where a periodic axis has fewer than 2 reach + 1 cells (each is then
  // walked once and no distance can be told from its place). offset may be null.
  // - periodic, n >= 2 reach + 1: c - reach .. c + reach taken modulo n (distinct);
  // - periodic, n < 2 reach + 1: every cell of the axis, once (walking c - 1 and c + 1 when
  //   they are the same cell would count a neighbour twice; the minimum image gives each
  //   pair its one separation);
  // - non-periodic: c - reach .. c + reach clipped to the grid. c may lie outside the grid
  //   (a probe point): it is clamped first, which keeps every cell within reach of the point.
  static constexpr int offsetUnknown = 1 << 20;
  GCSPH_HD int neighbourCells(int k, int c, int cell[], int offset[] = nullptr) const
  {
    const int n = dims[k];
    if (box.periodic[k]) {
      if (n < 2 * reach + 1) {
        for (int m = 0; m < n; ++m) {
          cell[m] = m;
          if (offset) offset[m] = offsetUnknown;
        }
        return n;
      }
      // c - reach .. c + reach modulo n, rotated so that the cells ascend: those that wrap
      // below 0 come last, those that wrap above n - 1 first.
      int m = 0;
      for (int d = -reach; d <= reach; ++d) {
        const int q = c + d;
        if (q >= n) {
          cell[m] = q - n;
          if (offset) offset[m] = d;
          ++m;
        }
      }
      for (int d = -reach; d <= reach; ++d) {
        const int q = c + d;
        if (q >= 0 && q < n) {
          cell[m] = q;
          if (offset) offset[m] = d;
          ++m;
        }
      }
      for (int d = -reach; d <= reach; ++d) {
        const int q = c + d;
        if (q < 0) {
          cell[m] = q + n;
          if (offset) offset[m] = d;
          ++m;
        }
      }
      return m;
    }
    if (c < 0) c = 0;
    if (c > n - 1) c = n - 1;
    const int lo = c - reach > 0 ? c - reach : 0;
    const int hi = c + reach < n - 1 ? c + reach : n - 1;
    int m = 0;
    for (int q = lo; q <= hi; ++q) {
      cell[m] = q;
      if (offset) offset[m] = q - c;
      ++m;
    }
    return m;
  }
};

}  // namespace gcsph::sph
