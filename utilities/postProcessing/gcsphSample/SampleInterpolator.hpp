#pragma once
// The kernel side of gcsphSample, behind a host-only interface (STYLE.md: heavy host
// headers stay out of kernel translation units, and kernel headers out of host ones).
//
// Built once per time from all particles (fluid and boundary): sorts them by cell, runs
// the correction pass (B of (10); Bhat is computed by the same pass but not used), then
// for each field component f: the corrected gradient grad^c f_j (7), (10) at every
// particle and the corrected interpolation (sph/Interpolation.hpp) at the sample points:
//   f(x) = sum_j V_j W(x - x_j) (f_j + grad^c f_j . (x - x_j)) / sum_j V_j W(x - x_j),
// exact for linear f wherever B did not fall back.
#include "parallel/Exec.hpp"
#include "sph/PeriodicBox.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace gcsph::sample {

class SampleInterpolator {
public:
  using Point = std::array<double, 3>;

  // positions and volumes V_j = m_j / rho_j of every particle, in any order; R is the
  // support radius (support * delta0 of system/sphSchemes; quintic kernel, h = R / 3).
  // Throws core::Error (sph::DomainCheckError) for particles outside a non-periodic box.
  SampleInterpolator(const parallel::Exec& exec, const sph::PeriodicBox<double>& box, double supportRadius,
                     const std::vector<Point>& positions, const std::vector<double>& volumes);
  ~SampleInterpolator();
  SampleInterpolator(const SampleInterpolator&) = delete;
  SampleInterpolator& operator=(const SampleInterpolator&) = delete;

  // Particles whose B fell back (their gradient is only consistent, not exact).
  std::int64_t fallbacks() const;

  // The field `values` (one per particle, in the constructor's order) interpolated at
  // `points` by the second-order fit of sph/QuadraticInterpolation.hpp (exact for quadratic
  // fields): NaN at a point with no particle within the support.
  std::vector<double> interpolate(const std::vector<double>& values, const std::vector<Point>& points) const;

  // Points of the last interpolate() whose quadratic fit was ill-conditioned and that got
  // the first-order corrected interpolation instead.
  std::int64_t firstOrderPoints() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gcsph::sample
