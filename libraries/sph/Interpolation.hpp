#pragma once
// Corrected SPH interpolation of a particle field to arbitrary points (probes, sample
// lines: gcsphSample), a first-order Shepard interpolation with the gradient correction:
//   f(x) = sum_j V_j W(x - x_j) (f_j + grad^c f_j . (x - x_j)) / sum_j V_j W(x - x_j).
// For a linear f, grad^c f_j is exact (CorrectedGradient.hpp), so every bracket equals
// f(x) and the normalised sum returns f(x) exactly, at walls and corners too; for a smooth
// f the error is O(h^2). grad^c f must be given for every particle that can be a
// neighbour of a point (usually all).
// A point with no particle within the support (sum_j V_j W = 0) gets a quiet NaN; the
// function returns how many such points there were so the caller can report them.
#include "parallel/Exec.hpp"
#include "parallel/Reduce.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "parallel/Workspace.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/PairPass.hpp"

#include <limits>

namespace gcsph::sph {

template <class Real, SphKernel K, class NV>
struct InterpolationFunctor {
  K kernel;
  NV nv;
  parallel::Span<const Real> volumes;
  parallel::Span<const Real> f;
  parallel::Span<const Vec3<Real>> gradF;
  parallel::Span<const Vec3<Real>> points;
  parallel::Span<Real> values;

  GCSPH_HD void operator()(Index k) const
  {
    const Vec3<Real> x = points[k];
    Real num = Real(0), den = Real(0);
    // d = x - x_j: the Taylor step from particle j to the point.
    nv.forEachNeighbourOfPoint(x, [&](Index j, const Vec3<Real>& d, Real r2) {
      const Real vw = volumes[j] * kernel.w(std::sqrt(r2));
      num += vw * (f[j] + dot(gradF[j], d));
      den += vw;
    });
    values[k] = den > Real(0) ? num / den : std::numeric_limits<Real>::quiet_NaN();
  }
};

namespace detail {
template <class Real>
struct CountNaN {
  parallel::Span<const Real> values;
  GCSPH_HD Index operator()(Index k) const { return values[k] == values[k] ? 0 : 1; }
};
}  // namespace detail

// Returns the number of points without support (value NaN).
template <class Real, SphKernel K, class NV>
Index correctedInterpolation(const parallel::Exec& exec, const K& kernel, const NV& nv,
                             parallel::Span<const Real> volumes, parallel::Span<const Real> f,
                             parallel::Span<const Vec3<Real>> gradF, parallel::Span<const Vec3<Real>> points,
                             parallel::Span<Real> values, parallel::Workspace& ws)
{
  parallel::parallelFor(exec, points.size(), InterpolationFunctor<Real, K, NV>{kernel, nv, volumes, f, gradF, points, values});
  return parallel::reduceSum<Index>(exec, points.size(), detail::CountNaN<Real>{values}, ws);
}

}  // namespace gcsph::sph
