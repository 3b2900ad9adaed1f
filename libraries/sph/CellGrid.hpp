#pragma once
// CellGrid<Real>: the uniform grid of the cell-linked list (DESIGN.md, Performance
// approach: cell size >= support radius R, so that every neighbour of a particle lies in
// the 3x3x3 block of cells around its own).
//
// Per axis:
// - periodic: the cells tile the length exactly, n = floor(L / target) cells of size
//   L / n >= target (target = R (1 + skin fraction)); cell 0 starts at the box's lower
//   corner. L < 2R is refused: a particle would then see two images of one neighbour,
//   which a minimum-image search cannot represent.
// - non-periodic: cells of size target starting one cell below the box and ending at
//   least one cell above it (n = ceil(L / target) + 2), so boundary particles slightly
//   outside the box still bin. Anything beyond that margin is outside the domain.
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

template <class Real>
struct CellGrid {
  static constexpr std::uint32_t invalidKey = 0xffffffffu;

  PeriodicBox<Real> box{};
  Vec3<Real> origin{};       // lower corner of cell (0,0,0)
  Vec3<Real> cellSize{};     // per axis, >= target size
  Vec3<Real> invCellSize{};  // 1 / cellSize
  int dims[3] = {0, 0, 0};   // cells per axis
  Real supportRadius = 0;

  // Builds the grid for a box and support radius R; cells are at least
  // R (1 + skinFraction) wide. Throws core::Error on a non-positive R, a negative or
  // non-finite box, a periodic length < R, or a grid with more than 2^31 - 2 cells.
  static CellGrid make(const PeriodicBox<Real>& box, Real supportRadius, Real skinFraction = Real(0));

  GCSPH_HD Index cellCount() const { return Index(dims[0]) * Index(dims[1]) * Index(dims[2]); }

  // The slack between the smallest cell and R: how far particles may move, in total
  // between two of them, before the cell list misses a pair (NeighbourSearch::needsResort).
  GCSPH_HD Real skin() const
  {
    Real s = cellSize[0];
    if (cellSize[1] < s) s = cellSize[1];
    if (cellSize[2] < s) s = cellSize[2];
    return s - supportRadius;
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
  // ascending and without repeats; returns how many (1 to 3).
  // - periodic, n >= 3: c-1, c, c+1 taken modulo n (three distinct cells);
  // - periodic, n < 3: every cell of the axis, once (c-1 and c+1 are then the same cell,
  //   or c itself: walking them all would count a neighbour twice; the minimum image
  //   gives each pair its one separation);
  // - non-periodic: c-1, c, c+1 clipped to the grid. c may lie outside the grid (a probe
  //   point): it is clamped first, which keeps every cell within one of the point.
  GCSPH_HD int neighbourCells(int k, int c, int out[3]) const
  {
    const int n = dims[k];
    if (box.periodic[k]) {
      if (n < 3) {
        for (int m = 0; m < n; ++m) out[m] = m;
        return n;
      }
      if (c == 0) {
        out[0] = 0, out[1] = 1, out[2] = n - 1;
      } else if (c == n - 1) {
        out[0] = 0, out[1] = n - 2, out[2] = n - 1;
      } else {
        out[0] = c - 1, out[1] = c, out[2] = c + 1;
      }
      return 3;
    }
    if (c < 0) c = 0;
    if (c > n - 1) c = n - 1;
    const int lo = c > 0 ? c - 1 : 0;
    const int hi = c < n - 1 ? c + 1 : n - 1;
    int m = 0;
    for (int q = lo; q <= hi; ++q) out[m++] = q;
    return m;
  }
};

}  // namespace gcsph::sph
