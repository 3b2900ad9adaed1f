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
// Solid-surface particles are always counted as neighbours (bodies are not box faces), and
// with mirrors their images too: a body through a symmetry plane continues beyond it, and
// without its images the fluid beside it near the plane was shifted towards the plane
// (ShiftingTest: 3.0 beta |u|_max dt along z beside a body's side; measured in
// tutorials/settlingCylinder, solids/SymmetryPlaneImages.hpp). The explicit images of a
// body's surface beyond a plane (those gcsphMeshSolids writes) are then skipped: the
// mirrors of the particles inside the box are the same points, and summing both counted
// the body twice beside the plane (ShiftingTest).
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
// are missed (they carry the smallest weights, (rbar/R)^2), unless the list has a skin
// (FluidSolverSettings::neighbourListSkin), which holds them. Because (17) is not weighted by
// the kernel, its sum jumps where a neighbour crosses R: pairs within a relative 1e-6 of R
// are left out, so that a lattice with sites exactly at R (r = 3 delta0 on the lattice)
// gives a symmetric sum whatever the round-off of each pair's r^2.
//
// The mirror images come from the neighbour list itself, in ONE walk of it (issue 7: the
// cell walk around each mirrored position this replaced cost as much as two or three
// neighbour passes). Why that finds every image: x_i and x_j lie on the same side of every
// face (both in the box), and for the reflection M in a face, |x_i - M x_j| >= |x_i - x_j|
// (the normal components add instead of cancelling: |(x_i - f) + (x_j - f)| >=
// |(x_i - f) - (x_j - f)| when both have one sign). The same holds axis by axis for a
// composition of reflections in faces of different axes (edges, corners). So an image
// M x_j within R of x_i comes from a j within R of x_i: a neighbour in the list. For each
// fluid neighbour j the walk adds the direct pair and its images in the faces near x_i
// (an image in a face farther than R from x_i lies farther than R), and x_i's own images
// are added once (i is not its own neighbour). The same approximation as for the direct
// pairs holds: an image of a j that came within R since the list was built is missed
// (and a particle a hair past a wall before the guard puts it back can have an image a
// hair closer than itself: both only at r ~ R, the smallest weights).
#include "parallel/Exec.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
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

// NV: a neighbour view (CsrNeighbourView.hpp's contract) whose `positions` member holds the
// current positions (the solver's CSR view: the store's positions, moved since the build).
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
    const auto add = [&](const Vec3<Real>& rij, Real r2) {
      const Real r = std::sqrt(r2);
      sumR += r;
      ++count;
      s += rij / (r2 * r);
    };
    const Vec3<Real> xi = nv.positions[i];
    const Mirrors m = in.mirrorBoxFaces ? mirrorsOf(xi) : Mirrors{};
    bool nearBoundary = false; // a boundary neighbour whose plane is nearer than nearDistance
    nv.forEachNeighbour(i, [&](Index j, const Vec3<Real>& rij, Real r2) {
      const particles::ParticleKind kj = in.kind[j];
      if (kj != particles::ParticleKind::fluid && r2 < r2max && dot(rij, in.normal[j]) < in.nearDistance)
        nearBoundary = true;
      if (in.mirrorBoxFaces && (kj == particles::ParticleKind::wall || kj == particles::ParticleKind::symmetry))
        return;
      if (in.mirrorBoxFaces && kj == particles::ParticleKind::solidSurface && outsideTheBox(nv.positions[j]))
        return; // a body's mirror image (SymmetryPlaneImages.hpp): its partner's images stand for it

      if (r2 > Real(0) && r2 < r2max)
        add(rij, r2);
      if (m.any && (kj == particles::ParticleKind::fluid || kj == particles::ParticleKind::solidSurface))
        addImages(m, rij, nv.positions[j], r2max, add);
    });
    if (m.any)
      addImages(m, Vec3<Real>{}, xi, r2max, add); // x_i's own images
    if (count == 0) {
      shift[i] = Vec3<Real>{};
      return;
    }
    const Real rbar = sumR / static_cast<Real>(count);
    Vec3<Real> d = (in.factor * rbar * rbar) * s;
    // Limit the component into each near boundary (its normal points into the fluid) so
    // that the particle stays keepOff from the boundary's plane (all of it where closer).
    // A second walk only where the first saw such a boundary (most particles see none).
    if (nearBoundary)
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
  // Beyond a face of a non-periodic axis (by more than 1e-6 R).
  GCSPH_HD bool outsideTheBox(const Vec3<Real>& x) const
  {
    const Real tolerance = Real(1e-6) * in.supportRadius;
    for (int a = 0; a < 3; ++a)
      if (!in.box.periodic[a] &&
          (x[a] < in.box.lower[a] - tolerance || x[a] > in.box.lower[a] + in.box.length[a] + tolerance))
        return true;
    return false;
  }
  // The faces of the non-periodic axes within R of x_i, and x_i mirrored in each: per axis
  // a not reflected, reflected in its lower face (lo[a] = 2 lower - x_i) or in its upper
  // one (hi[a]); both only where the box is thinner than 2R on that axis.
  struct Mirrors {
    bool any = false;
    int nearLo = 0, nearHi = 0; // bit a: that face of axis a is within R
    Vec3<Real> lo{}, hi{};
  };
  GCSPH_HD Mirrors mirrorsOf(const Vec3<Real>& x) const
  {
    Mirrors m;
    const Real reach = in.supportRadius;
    for (int a = 0; a < 3; ++a) {
      if (in.box.periodic[a])
        continue;
      const Real lower = in.box.lower[a], upper = in.box.lower[a] + in.box.length[a];
      if (x[a] - lower < reach)
        m.nearLo |= 1 << a;
      if (upper - x[a] < reach)
        m.nearHi |= 1 << a;
      m.lo[a] = Real(2) * lower - x[a];
      m.hi[a] = Real(2) * upper - x[a];
    }
    m.any = (m.nearLo | m.nearHi) != 0;
    return m;
  }
  // The images of a particle at xj (separation rij = x_i - x_j) in every combination of
  // the near faces (one face per axis: images of images, in a box thinner than R, are not
  // summed). For a reflection M, x_i - M x_j = M (M x_i - x_j): the separation is formed
  // from the mirrored x_i and mirrored back, on each reflected axis -((M x_i)_a - x_j,a).
  template <class Add>
  GCSPH_HD void addImages(const Mirrors& m, const Vec3<Real>& rij, const Vec3<Real>& xj, Real r2max, Add& add) const
  {
    for (int dz = 0; dz < 3; ++dz) {
      if (!allowed(m, 2, dz))
        continue;
      for (int dy = 0; dy < 3; ++dy) {
        if (!allowed(m, 1, dy))
          continue;
        for (int dx = 0; dx < 3; ++dx) {
          if (!allowed(m, 0, dx) || (dx == 0 && dy == 0 && dz == 0))
            continue;
          const Vec3<Real> rim{dx == 0 ? rij.x : -((dx == 1 ? m.lo.x : m.hi.x) - xj.x),
                               dy == 0 ? rij.y : -((dy == 1 ? m.lo.y : m.hi.y) - xj.y),
                               dz == 0 ? rij.z : -((dz == 1 ? m.lo.z : m.hi.z) - xj.z)};
          const Real r2 = norm2(rim);
          if (r2 > Real(0) && r2 < r2max)
            add(rim, r2);
        }
      }
    }
  }
  // Axis a unreflected (digit 0), or reflected in its lower (1) or upper (2) face if near.
  GCSPH_HD static bool allowed(const Mirrors& m, int a, int digit)
  {
    return digit == 0 || (((digit == 1 ? m.nearLo : m.nearHi) >> a) & 1) != 0;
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
