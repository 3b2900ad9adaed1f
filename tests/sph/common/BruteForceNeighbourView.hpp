#pragma once
// BruteForceNeighbourView<Real>: a test-only neighbour view that follows the neighbour-view
// contract (sph/CsrNeighbourView.hpp) by testing every particle: f(j, x_i - x_j, r2) for
// all j != i with r2 < R^2, in ascending j; no periodicity. O(N) per particle: it keeps the
// operator tests independent of the neighbour search, on small particle sets.
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"

namespace gcsph::test {

template <class Real>
struct BruteForceNeighbourView {
  parallel::Span<const Vec3<Real>> positions{};
  Real radius2 = 0;

  GCSPH_HD Index size() const { return positions.size(); }

  template <class F>
  GCSPH_HD void forEachNeighbour(Index i, F&& f) const
  {
    const Vec3<Real> xi = positions[i];
    for (Index j = 0; j < positions.size(); ++j) {
      if (j == i) continue;
      const Vec3<Real> rij = xi - positions[j];
      const Real r2 = dot(rij, rij);
      if (r2 < radius2) f(j, rij, r2);
    }
  }

  template <class F>
  GCSPH_HD void forEachNeighbourOfPoint(const Vec3<Real>& x, F&& f) const
  {
    for (Index j = 0; j < positions.size(); ++j) {
      const Vec3<Real> d = x - positions[j];
      const Real r2 = dot(d, d);
      if (r2 < radius2) f(j, d, r2);
    }
  }
};

}  // namespace gcsph::test
