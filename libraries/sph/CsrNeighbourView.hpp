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
// The list is exact for the positions it was built from (CsrNeighbourList::build); rebuild
// it whenever the positions change. No r2 < R^2 test is repeated here: the build applied it
// to these same positions with the same arithmetic.
//
// AnyPeriodic (issue 7, specialisation on the scene): true, the general view, takes the
// minimum image of every separation; false is for a box without periodic axes, where the
// minimum image is the identity, and leaves it out of the pair loop (the same rij, bit for
// bit). withoutPeriodicAxes() makes one from a general view and refuses a periodic box.
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/PeriodicBox.hpp"

#include <stdexcept>

namespace gcsph::sph {

template <class Real, bool AnyPeriodic = true>
struct CsrNeighbourView {
  static constexpr bool anyPeriodic = AnyPeriodic;
  PeriodicBox<Real> box{};
  parallel::Span<const Vec3<Real>> positions{};  // sorted order, as at the build
  parallel::Span<const Index> offsets{};         // size() + 1
  parallel::Span<const Index> indices{};         // offsets[size()] entries

  GCSPH_HD Index size() const { return positions.size(); }
  GCSPH_HD Index neighbourCount(Index i) const { return offsets[i + 1] - offsets[i]; }

  template <class F>
  GCSPH_HD void forEachNeighbour(Index i, F&& f) const
  {
    const Vec3<Real> xi = positions[i];
    const Index end = offsets[i + 1];
    for (Index k = offsets[i]; k < end; ++k) {
      const Index j = indices[k];
      Vec3<Real> rij = xi - positions[j];
      if constexpr (AnyPeriodic) rij = box.minimumImage(rij);
      f(j, rij, norm2(rij));
    }
  }

  CsrNeighbourView<Real, false> withoutPeriodicAxes() const
  {
    if (box.anyPeriodic())
      throw std::logic_error("CsrNeighbourView::withoutPeriodicAxes: the box has a periodic axis; use the general view");
    return CsrNeighbourView<Real, false>{box, positions, offsets, indices};
  }
};

}  // namespace gcsph::sph
