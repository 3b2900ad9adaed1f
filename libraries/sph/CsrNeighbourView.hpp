#pragma once
// CsrNeighbourView<Real>: a neighbour view over a stored neighbour list in compressed
// sparse row form (Cabana_VerletList, AMReX_NeighborList): the neighbours of i are
// indices[offsets[i] .. offsets[i+1]), ascending. Positions are re-read to form rij.
//
// THE NEIGHBOUR-VIEW CONTRACT (shared with the operators; CellWalkView follows it too):
// a view NV<Real> is a small trivially copyable struct captured by value in kernels with
//   template <class F> GCSPH_HD void forEachNeighbour(Index i, F&& f) const;
// calling f(Index j, const Vec3<Real>& rij, Real r2) for every particle j != i with
// r2 = |rij|^2 < R^2, rij = x_i - x_j taken as the minimum image on periodic axes
// (PeriodicBox::minimumImage). Here j comes in ascending sorted-array index.
//
// The list is exact for the positions it was built from (CsrNeighbourList::build): no
// r2 < R^2 test is needed there, the build applied it to these same positions with the same
// arithmetic (cutoff2 = +inf, the default: the test below passes every finite r^2). A list
// built with a skin (for
// R + s, FluidSolverSettings::neighbourListSkin) stays valid while particles move up to s/2;
// its view then has cutoff2 = R^2 and skips the pairs beyond R at the current positions.
//
// Two layouts of the same list (issue 7; NeighbourListLayout, chosen when the list is
// built, read through the same view, so every pass takes either):
//   rows:   the neighbours of i are indices[offsets[i] .. offsets[i + 1]) (CSR);
//   slices: sliced ELL, slices of sliceWidth = 32 consecutive particles (a warp): the k-th
//           neighbour of i is indices[offsets[i / 32] + k 32 + i % 32], for k < counts[i];
//           each slice is padded to its longest row (padding is never read). The 32
//           threads of a warp then read their k-th neighbours from 32 consecutive entries
//           (one 128-byte line) instead of 32 rows, and the fill writes them so too.
// Both give each particle the same neighbours in the same ascending order: the passes'
// results are the same bit for bit.
//
// AnyPeriodic (issue 7, specialisation on the scene): true, the general view, takes the
// minimum image of every separation; false is for a box without periodic axes, where the
// minimum image is the identity, and leaves it out of the pair loop (the same rij, bit for
// bit). withoutPeriodicAxes() makes one from a general view and refuses a periodic box.
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/NeighbourListLayout.hpp"
#include "sph/PeriodicBox.hpp"

#include <cmath>
#include <stdexcept>

namespace gcsph::sph {

// Where the row of particle i lies in a list's indices: entries first, first + stride, ...,
// up to (not including) end. counts empty: rows (CSR), else slices (see the header).
struct NeighbourRow {
  static constexpr Index sliceWidth = 32;
  Index first, end, stride;
  GCSPH_HD static NeighbourRow of(Index i, parallel::Span<const Index> offsets, parallel::Span<const Index> counts)
  {
    if (counts.size() == 0)
      return {offsets[i], offsets[i + 1], 1};
    const Index first = offsets[i / sliceWidth] + i % sliceWidth;
    return {first, first + counts[i] * sliceWidth, sliceWidth};
  }
};

template <class Real, bool AnyPeriodic = true>
struct CsrNeighbourView {
  static constexpr bool anyPeriodic = AnyPeriodic;
  PeriodicBox<Real> box{};
  parallel::Span<const Vec3<Real>> positions{};  // sorted order, as at the build
  parallel::Span<const Index> offsets{};         // rows: size() + 1; slices: slices + 1
  parallel::Span<const Index> indices{};         // offsets.back() entries
  parallel::Span<const Index> counts{};          // slices: size(); rows: empty
  Real cutoff2 = Real(INFINITY);                 // R^2 of a list with a skin (see the header)

  GCSPH_HD Index size() const { return positions.size(); }
  GCSPH_HD Index neighbourCount(Index i) const
  {
    return counts.size() == 0 ? offsets[i + 1] - offsets[i] : counts[i];
  }

  template <class F>
  GCSPH_HD void forEachNeighbour(Index i, F&& f) const
  {
    const Vec3<Real> xi = positions[i];
    const NeighbourRow row = NeighbourRow::of(i, offsets, counts);
    for (Index k = row.first; k < row.end; k += row.stride) {
      const Index j = indices[k];
      Vec3<Real> rij = xi - positions[j];
      if constexpr (AnyPeriodic) rij = box.minimumImage(rij);
      const Real r2 = norm2(rij);
      if (r2 < cutoff2) f(j, rij, r2);
    }
  }

  CsrNeighbourView<Real, false> withoutPeriodicAxes() const
  {
    if (box.anyPeriodic())
      throw std::logic_error("CsrNeighbourView::withoutPeriodicAxes: the box has a periodic axis; use the general view");
    return CsrNeighbourView<Real, false>{box, positions, offsets, indices, counts, cutoff2};
  }
};

}  // namespace gcsph::sph
