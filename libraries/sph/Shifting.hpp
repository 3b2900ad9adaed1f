#pragma once
// Particle shifting (17)-(19) (NUMERICS.md, "Particle shifting"), fluid particles only:
//   delta r_i = beta |u|_max dt sum_j (rbar_i^2 / r_ij^2) e_ij,   rbar_i = mean |r_ij|.
// What stands for the space beyond a boundary in the sum:
// - mirrorBoxFaces (the solver's choice): the box's wall and symmetry faces (every face of
//   a non-periodic axis) are mirrors: the sum runs over the fluid neighbours AND their
//   images in every face (and pair, triple of faces at edges and corners) within the
//   support, and skips the one layer of wall and symmetry particles. The space beyond the
//   face is then filled as the fluid fills its side, so the fill's lattice (fluid at
//   delta0/2 from every face) is a fixed point right up to walls, edges and corners, and a
//   particle that comes closer than delta0/2 meets its own image at twice its distance,
//   which pushes it back. Why: (17) is not short-ranged (with 1/r^2 weights every shell of
//   neighbours contributes alike), so one layer of boundary particles stands for far less
//   than the half-space it bounds; summed over them, (17) at a particle delta0/4 from the
//   left wall of the cavity, near the top-left corner, pointed INTO the wall (-9.4 along x
//   in units of beta |u|_max dt; removed there), nothing pushed particles that reached a
//   wall back, and they piled up at the guard's clearance (delta0 = 0.025, t = 0.1 s).
// - otherwise every neighbour within the support counts, boundary particles included.
// Solid-surface particles are always counted as neighbours (bodies are not box faces).
// Near a boundary (a boundary neighbour j whose plane, through x_j with normal n_j, lies
// closer than `nearDistance` to x_i) the component of delta r_i along -n_j, i.e. INTO the
// boundary, is limited so that x_i stays `keepOff` from that plane, or removed where it is
// already closer (the paper is silent; without it shifting can push particles through a
// one-layer wall: a close neighbour's 1/r^2 outweighs any image). The fields follow by first-order Taylor expansion (18)-(19):
// delta u = delta r . grad^c u, delta p = grad^c p . delta r and
// delta rho = (rho0/rho)^(gamma-1) delta p / cs^2; p is then reset from rho by (4) so that
// state stays on the equation of state (the same to first order).
//
// Two kernels: ShiftingDisplacement computes delta r for every particle (0 for boundary
// particles) from the current positions only, ShiftingApply moves and corrects. The
// neighbour view may be a list built a little earlier (before the position update of the
// step): pairs are re-tested against R here, and pairs that came within R since the build
// are missed (they carry the smallest weights, (rbar/R)^2). The images are found with a
// cell walk (`images`, a CellWalkView of the current positions) around each mirrored
// position. Because (17) is not weighted by the kernel, its sum jumps where a neighbour
// crosses R: pairs within a relative 1e-6 of R are left out, so that a lattice with sites
// exactly at R (r = 3 delta0 on the lattice) gives a symmetric sum whatever the round-off
// of each pair's r^2.
#include "parallel/Exec.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/CellWalkView.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/Mat3.hpp"
#include "sph/PeriodicBox.hpp"

#include <cmath>

namespace gcsph::sph {

template <class Real> struct ShiftingInputs {
  parallel::Span<const particles::ParticleKind> kind{};
  parallel::Span<const Vec3<Real>> normal{};
  Real supportRadius = Real(0);
  Real nearDistance = Real(0); // plane distance below which a boundary counts as near
  Real factor = Real(0);       // beta |u|_max dt
  // Shifting towards a near boundary stops keepOff from its plane; infinite: no shifting
  // towards it at all. With mirror images the solver allows delta0/2 (the fill's offset):
  // a particle pushed off the lattice towards a wall must be able to go back.
  Real keepOff = Real(INFINITY);
  bool mirrorBoxFaces = false; // images in the faces of the non-periodic axes of `box`
  PeriodicBox<Real> box{};
};

template <class Real, class NV> struct ShiftingDisplacement {
  NV nv;
  ShiftingInputs<Real> in;
  parallel::Span<Vec3<Real>> shift;
  CellWalkView<Real> images{}; // current positions; read only with in.mirrorBoxFaces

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
    const auto add = [&](const Vec3<Real>& rij, Real r2) {
      const Real r = std::sqrt(r2);
      sumR += r;
      ++count;
      s += rij / (r2 * r);
    };
    nv.forEachNeighbour(i, [&](Index j, const Vec3<Real>& rij, Real r2) {
      if (!(r2 > Real(0) && r2 < r2max))
        return;
      if (in.mirrorBoxFaces && (in.kind[j] == particles::ParticleKind::wall ||
                                in.kind[j] == particles::ParticleKind::symmetry))
        return;
      add(rij, r2);
    });
    if (in.mirrorBoxFaces)
      addImages(i, r2max, add);
    if (count == 0) {
      shift[i] = Vec3<Real>{};
      return;
    }
    const Real rbar = sumR / static_cast<Real>(count);
    Vec3<Real> d = (in.factor * rbar * rbar) * s;
    // Limit the component into each near boundary (its normal points into the fluid) so
    // that the particle stays keepOff from the boundary's plane (all of it where closer).
    nv.forEachNeighbour(i, [&](Index j, const Vec3<Real>& rij, Real r2) {
      if (!(r2 < r2max) || in.kind[j] == particles::ParticleKind::fluid)
        return;
      const Vec3<Real> n = in.normal[j];
      const Real h = dot(rij, n); // distance from the plane
      if (!(h < in.nearDistance))
        return;
      const Real dn = dot(d, n);
      const Real allowed = h > in.keepOff ? in.keepOff - h : Real(0); // <= 0
      if (dn < allowed)
        d -= (dn - allowed) * n;
    });
    shift[i] = d;
  }

private:
  // The images of the fluid particles in the box faces within R of x_i (an image in a face
  // at distance h from x_i lies at least h from x_i), and in every combination of them
  // (edges, corners): for a
  // reflection M (a set of axes, each reflected in one of its faces),
  // x_i - M x_k = M (M x_i - x_k), so the walk runs around the mirrored position M x_i and
  // the separation is mirrored back. x_i's own image is among them. Images of images (a
  // box thinner than R reflected in both faces of one axis in turn) are not summed.
  template <class Add> GCSPH_HD void addImages(Index i, Real r2max, Add& add) const
  {
    const Vec3<Real> x = images.positions[i];
    const Real reach = in.supportRadius;
    bool near[3][2]; // near[a][0]: the lower face of axis a within R, near[a][1]: the upper
    for (int a = 0; a < 3; ++a) {
      const Real lo = in.box.lower[a], hi = in.box.lower[a] + in.box.length[a];
      near[a][0] = !in.box.periodic[a] && x[a] - lo < reach;
      near[a][1] = !in.box.periodic[a] && hi - x[a] < reach;
    }
    // Per axis: not reflected, reflected in its lower or in its upper face (base-3 digits).
    for (int combo = 1; combo < 27; ++combo) {
      bool valid = true;
      bool flip[3];
      Vec3<Real> xm = x;
      for (int a = 0, c = combo; a < 3; ++a, c /= 3) {
        const int digit = c % 3;
        flip[a] = digit != 0;
        if (digit == 0)
          continue;
        if (!near[a][digit - 1]) {
          valid = false;
          break;
        }
        const Real face = digit == 1 ? in.box.lower[a] : in.box.lower[a] + in.box.length[a];
        xm[a] = Real(2) * face - x[a];
      }
      if (!valid)
        continue;
      images.forEachNeighbourOfPoint(xm, [&](Index k, const Vec3<Real>& rmk, Real r2) {
        if (in.kind[k] != particles::ParticleKind::fluid || !(r2 > Real(0) && r2 < r2max))
          return;
        Vec3<Real> rik = rmk;
        for (int a = 0; a < 3; ++a)
          if (flip[a])
            rik[a] = -rik[a];
        add(rik, r2);
      });
    }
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
