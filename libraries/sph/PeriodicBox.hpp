#pragma once
// PeriodicBox<Real>: the domain box of a case and which of its axes are periodic
// (constant/boundaryConditions `periodic` faces, NUMERICS.md "Periodic": minimum-image
// neighbour search, positions wrapped). Trivially copyable, captured by value in kernels.
// Non-periodic axes are never wrapped: a particle outside the box there is an error the
// neighbour search reports (DomainCheck.hpp), never something silently fixed here.
#include "parallel/Macros.hpp"
#include "parallel/Vec3.hpp"

#include <cmath>

namespace gcsph::sph {

template <class Real>
struct PeriodicBox {
  Vec3<Real> lower{};   // lower corner of the domain
  Vec3<Real> length{};  // edge lengths (>= 0; > 0 on periodic axes)
  bool periodic[3] = {false, false, false};

  GCSPH_HD constexpr Vec3<Real> upper() const { return lower + length; }
  GCSPH_HD constexpr bool anyPeriodic() const { return periodic[0] || periodic[1] || periodic[2]; }

  // The minimum image of a separation d = x_i - x_j: on each periodic axis the component
  // is shifted by a multiple of the length into [-L/2, L/2). Components already there are
  // left alone without a division: in a neighbour walk that is almost every pair, and the
  // division would otherwise dominate the walk. floor(t + 1/2) rather than round() so
  // that the rare shifted component resolves the same way on every back-end.
  GCSPH_HD Vec3<Real> minimumImage(Vec3<Real> d) const
  {
    for (int k = 0; k < 3; ++k) {
      if (periodic[k]) {
        const Real l = length[k];
        const Real half = Real(0.5) * l;
        if (d[k] < -half || d[k] >= half) d[k] -= l * std::floor(d[k] / l + Real(0.5));
      }
    }
    return d;
  }

  // x brought into [lower, lower + L) on each periodic axis; other axes unchanged.
  GCSPH_HD Vec3<Real> wrap(Vec3<Real> x) const
  {
    for (int k = 0; k < 3; ++k) {
      if (periodic[k]) {
        const Real l = length[k];
        Real t = x[k] - lower[k];
        t -= l * std::floor(t / l);
        // Rounding can leave t == l for a t just below 0 (e.g. -1e-20): fold it back.
        if (t >= l) t -= l;
        if (t < Real(0)) t = Real(0);
        x[k] = lower[k] + t;
      }
    }
    return x;
  }
};

}  // namespace gcsph::sph
