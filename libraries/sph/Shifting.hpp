#pragma once
// Particle shifting (17)-(19) (NUMERICS.md, "Particle shifting"), fluid particles only:
//   delta r_i = beta |u|_max dt sum_j (rbar_i^2 / r_ij^2) e_ij,   rbar_i = mean |r_ij|,
// over every neighbour j within the support (fluid and boundary: boundary particles push
// fluid away). Near a boundary (a boundary neighbour j whose plane, through x_j with
// normal n_j, lies closer than `nearDistance` to x_i) the component of delta r_i along
// -n_j, i.e. INTO the boundary, is removed (the paper is silent; without it shifting
// pushes particles through a one-layer wall). The fields follow by first-order Taylor
// expansion (18)-(19): delta u = delta r . grad^c u, delta p = grad^c p . delta r and
// delta rho = (rho0/rho)^(gamma-1) delta p / cs^2; p is then reset from rho by (4) so that
// state stays on the equation of state (the same to first order).
//
// Two kernels: ShiftingDisplacement computes delta r for every particle (0 for boundary
// particles) from the current positions only, ShiftingApply moves and corrects. The
// neighbour view may be a list built a little earlier (before the position update of the
// step): pairs are re-tested against R here, and pairs that came within R since the build
// are missed (they carry the smallest weights, (rbar/R)^2). Because (17) is not weighted by
// the kernel, its sum jumps where a neighbour crosses R: pairs within a relative 1e-6 of R
// are left out, so that a lattice with sites exactly at R (r = 3 delta0 on the lattice)
// gives a symmetric sum whatever the round-off of each pair's r^2.
#include "parallel/Exec.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/Mat3.hpp"

namespace gcsph::sph {

template <class Real> struct ShiftingInputs {
  parallel::Span<const particles::ParticleKind> kind{};
  parallel::Span<const Vec3<Real>> normal{};
  Real supportRadius = Real(0);
  Real nearDistance = Real(0); // plane distance below which a boundary counts as near
  Real factor = Real(0);       // beta |u|_max dt
};

template <class Real, class NV> struct ShiftingDisplacement {
  NV nv;
  ShiftingInputs<Real> in;
  parallel::Span<Vec3<Real>> shift;

  GCSPH_HD void operator()(Index i) const
  {
    if (in.kind[i] != particles::ParticleKind::fluid || in.factor == Real(0)) {
      shift[i] = Vec3<Real>{};
      return;
    }
    const Real rmax = in.supportRadius * (Real(1) - Real(1e-6));
    const Real r2max = rmax * rmax;
    Real sumR = Real(0);
    Index count = 0;
    Vec3<Real> s{}; // sum_j e_ij / r^2
    nv.forEachNeighbour(i, [&](Index, const Vec3<Real>& rij, Real r2) {
      if (!(r2 > Real(0) && r2 < r2max))
        return;
      const Real r = std::sqrt(r2);
      sumR += r;
      ++count;
      s += rij / (r2 * r);
    });
    if (count == 0) {
      shift[i] = Vec3<Real>{};
      return;
    }
    const Real rbar = sumR / static_cast<Real>(count);
    Vec3<Real> d = (in.factor * rbar * rbar) * s;
    // Remove the component into each near boundary (its normal points into the fluid).
    nv.forEachNeighbour(i, [&](Index j, const Vec3<Real>& rij, Real r2) {
      if (!(r2 < r2max) || in.kind[j] == particles::ParticleKind::fluid)
        return;
      const Vec3<Real> n = in.normal[j];
      if (!(dot(rij, n) < in.nearDistance))
        return;
      const Real dn = dot(d, n);
      if (dn < Real(0))
        d -= dn * n;
    });
    shift[i] = d;
  }
};

template <class Real> struct ShiftingApply {
  parallel::Span<const particles::ParticleKind> kind;
  parallel::Span<const Vec3<Real>> shift;
  parallel::Span<const Mat3<Real>> gradU; // (grad u)_ab = d u_b / d x_a
  parallel::Span<const Vec3<Real>> gradP;
  EquationOfState<Real> eos;
  parallel::Span<Vec3<Real>> position;
  parallel::Span<Vec3<Real>> velocity;
  parallel::Span<Real> rho;
  parallel::Span<Real> p;

  GCSPH_HD void operator()(Index i) const
  {
    if (kind[i] != particles::ParticleKind::fluid)
      return;
    const Vec3<Real> d = shift[i];
    position[i] += d;
    velocity[i] += transposeTimes(gradU[i], d);    // (18) for u
    const Real dp = dot(gradP[i], d);              // (18) for p
    rho[i] += eos.densityPerPressure(rho[i]) * dp; // (19)
    p[i] = eos.pressure(rho[i]);
  }
};

} // namespace gcsph::sph
