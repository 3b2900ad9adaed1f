#pragma once
// Second-order interpolation of a particle field to arbitrary points (gcsphSample): at
// each point x a weighted least-squares fit of a quadratic to the neighbours' values,
//   f_j ~ a + g . s_j + s_j^T H s_j / 2,   s_j = (x_j - x) / h,   weights V_j W(|x - x_j|),
// i.e. the 10 x 10 normal equations of the basis (1, s, s_a s_b / (1 + delta_ab)) solved by
// smallSolve<10>; f(x) = a. Exact for every quadratic field wherever the neighbourhood
// resolves one (walls and corners included: the one-sided support has >= 3 layers), error
// O(h^3) for a smooth field. The first-order corrected interpolation (Interpolation.hpp) is
// exact only for linear fields: on the parabola of Poiseuille flow it is off by 2 % of the
// maximum at 10 particles across, which the sampled lines then report as the solver's error.
// Fallback: where the system is ill-conditioned (reciprocal pivot ratio below 1e-12: too
// few or degenerate neighbours) the point gets the first-order value (its gradF given) and
// is flagged; a point with no neighbour gets a quiet NaN. Both are counted for the caller.
#include "parallel/Exec.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/Reduce.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "parallel/Workspace.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/SmallSolve.hpp"
#include "sph/Unroll.hpp"

#include <cstdint>
#include <limits>

namespace gcsph::sph {

struct QuadraticInterpolationCounts {
  Index unsupported = 0; // no neighbour: NaN
  Index fellBack = 0;    // first-order value
};

template <class Real, SphKernel K, class NV> struct QuadraticInterpolationFunctor {
  K kernel;
  NV nv;
  parallel::Span<const Real> volumes;
  parallel::Span<const Real> f;
  parallel::Span<const Vec3<Real>> gradF; // for the fallback
  parallel::Span<const Vec3<Real>> points;
  parallel::Span<Real> values;
  parallel::Span<std::int32_t> status; // 0 quadratic, 1 first-order fallback, 2 unsupported

  GCSPH_HD static void basis(const Vec3<double>& s, double (&p)[10])
  {
    p[0] = 1;
    p[1] = s.x;
    p[2] = s.y;
    p[3] = s.z;
    p[4] = 0.5 * s.x * s.x;
    p[5] = 0.5 * s.y * s.y;
    p[6] = 0.5 * s.z * s.z;
    p[7] = s.x * s.y;
    p[8] = s.x * s.z;
    p[9] = s.y * s.z;
  }

  GCSPH_HD void operator()(Index k) const
  {
    const Vec3<Real> x = points[k];
    const double invH = 1.0 / static_cast<double>(kernel.h());
    double m[10][10] = {};
    double rhs[10] = {};
    double num1 = 0, den = 0; // the first-order value (Interpolation.hpp), for the fallback
    nv.forEachNeighbourOfPoint(x, [&](Index j, const Vec3<Real>& d, Real r2) {
      // d = x - x_j
      const double w = static_cast<double>(volumes[j] * kernel.w(std::sqrt(r2)));
      if (!(w > 0))
        return;
      const Vec3<double> s{-static_cast<double>(d.x) * invH, -static_cast<double>(d.y) * invH,
                           -static_cast<double>(d.z) * invH};
      double p[10];
      basis(s, p);
      GCSPH_UNROLL
      for (int a = 0; a < 10; ++a) {
        rhs[a] += w * static_cast<double>(f[j]) * p[a];
        GCSPH_UNROLL
        for (int b = 0; b < 10; ++b)
          m[a][b] += w * p[a] * p[b];
      }
      num1 += w * static_cast<double>(f[j] + dot(gradF[j], d));
      den += w;
    });
    if (!(den > 0)) {
      values[k] = std::numeric_limits<Real>::quiet_NaN();
      status[k] = 2;
      return;
    }
    const double rcond = smallSolve<10, double>(m, rhs);
    if (rcond > 1e-12) {
      values[k] = static_cast<Real>(rhs[0]);
      status[k] = 0;
    } else {
      values[k] = static_cast<Real>(num1 / den);
      status[k] = 1;
    }
  }
};

namespace detail {
struct StatusIs {
  parallel::Span<const std::int32_t> status;
  std::int32_t value;
  GCSPH_HD Index operator()(Index k) const { return status[k] == value ? 1 : 0; }
};
} // namespace detail

// values[k] = the quadratic fit at points[k]; status (one per point) as above.
template <class Real, SphKernel K, class NV>
QuadraticInterpolationCounts
quadraticInterpolation(const parallel::Exec& exec, const K& kernel, const NV& nv, parallel::Span<const Real> volumes,
                       parallel::Span<const Real> f, parallel::Span<const Vec3<Real>> gradF,
                       parallel::Span<const Vec3<Real>> points, parallel::Span<Real> values,
                       parallel::Span<std::int32_t> status, parallel::Workspace& ws)
{
  parallel::parallelFor(
      exec, points.size(),
      QuadraticInterpolationFunctor<Real, K, NV>{kernel, nv, volumes, f, gradF, points, values, status});
  const parallel::Span<const std::int32_t> st = status;
  return {parallel::reduceSum<Index>(exec, points.size(), detail::StatusIs{st, 2}, ws),
          parallel::reduceSum<Index>(exec, points.size(), detail::StatusIs{st, 1}, ws)};
}

} // namespace gcsph::sph
