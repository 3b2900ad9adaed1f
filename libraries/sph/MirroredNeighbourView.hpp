#pragma once
// Whole mirror images at the box's symmetry planes for the fluid's sums (issues 5, 6; the
// paper is silent; FluidSolverSettings::symmetryPlanes mirror). A symmetry plane stands
// for the mirrored domain. With the one layer of symmetry particles ON the plane the fluid's
// operators see the space beyond it only through that layer: a wall meeting the plane ends
// there, a body through it has only its explicit images (solids/SymmetryPlaneImages.hpp),
// and the wall's images beside an empty far side let a checkerboard grow along the
// wall/symmetry edges (geometry/WallImages.hpp). This view wraps a neighbour view so that
// a particle i within R of a plane (fluid, or a wall or body particle: not the symmetry
// layer) sees the mirrored domain itself: every neighbour j
// and its reflections in each near plane and each pair and triple of near planes on
// distinct axes (edges, corners), and i's own reflections; the symmetry layer and the
// explicit images beyond the planes (boundary particles beyond a plane) are left out,
// the reflections of the particles inside stand for them; a particle ON a plane (a wall's
// edge row) is its own image there and is not handed on twice. A reflected neighbour is handed
// to the callback with a fourth argument, the axes (bit a) along which its vectors change
// sign (PairPass.hpp passes it to the evaluator's pairMirrored, which reflects u_j or a_j);
// scalars (V, p, rho) are the same. Symmetry particles, and particles farther than R from
// every plane, see the wrapped view unchanged.
// Whether the boundary particles' own sums (B, grad u, grad p; not the boundary values (25),
// (27), which have their own images of the fluid, BoundaryValues.hpp) see the mirrored domain
// too: they do here (a wall particle beside a plane then gets its a = grad p / rho, which
// L2 of (14) reads, from a whole support).
//
// Measured (2026-12-25, CPU, float; multiParticle's spheres in the quick 10 x 14 x 8 mm box
// at delta0 5e-4, dt 2e-5, symmetry x faces, walls elsewhere): NOT a cure for the
// wall/symmetry edges. With the mirrored sums the run stopped at 21 ms at the x = L plane /
// z = B wall edge (rho/rho0 within [0.948, 1.054] at 20 ms), at 18.5 ms with the boundary
// values' own fluid images off (rho/rho0 [0.995, 1.0097] at 15 ms); with the layer (the
// default) [0.9983, 1.0028] at 20 ms and a stop at 51 ms beneath a sphere; with the wall
// images of geometry/WallImages.hpp and the layer a stop at 30 ms at such an edge. So the
// fluid seeing the wall go on beyond the plane, in any form, lets the edge mode grow; what
// in the wall's values there feeds it is not found yet; the mass correction damps it (with
// Gamma 10 instead of 1 the layer and this view ran alike to 60 ms, the end of those runs,
// rho/rho0 within [1.0016, 1.0106] there; the wall images with it to 40 ms, their end). Hence sphSchemes symmetryPlanes layer by default, mirror an experimental choice
// (its sums are exact: the test against the explicitly mirrored domain).
// Why the list holds every image: x_i and x_j lie on the fluid's side of each plane, and for
// the reflection M in it |x_i - M x_j| >= |x_i - x_j| (Shifting.hpp has the argument, also
// for compositions), so an image within R comes from a neighbour within R.
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/MirrorPlanes.hpp"

#include <cmath>

namespace gcsph::sph {

template <class Real, class NV> struct MirroredNeighbourView {
  static constexpr bool anyPeriodic = NV::anyPeriodic;
  NV nv;
  parallel::Span<const particles::ParticleKind> kind;
  MirrorPlanes<Real> planes; // count 0: the wrapped view unchanged; positions: nv's
  Real reach;                // R: images at or beyond it are not handed on
  Real tolerance;            // how far beyond a plane a boundary particle counts as an image

  GCSPH_HD Index size() const { return nv.size(); }

  template <class F> GCSPH_HD void forEachNeighbour(Index i, F&& f) const
  {
    unsigned near = 0u;
    Vec3<Real> xi{};
    if (planes.count > 0 && kind[i] != particles::ParticleKind::symmetry) {
      xi = planes.positions[i];
      for (int m = 0; m < planes.count; ++m) {
        const Real h = (xi[planes.axis[m]] - planes.coordinate[m]) * planes.side[m];
        if (h < reach)
          near |= 1u << m;
      }
    }
    if (near == 0u) {
      nv.forEachNeighbour(i, f);
      return;
    }
    const Real r2max = reach * reach;
    // Every non-empty set of near planes on distinct axes: its reflection of a separation
    // x_i - x_j (on a reflected axis, x_i - M x_j = 2 (x_i - c) - (x_i - x_j)).
    const auto images = [&](Index j, const Vec3<Real>& rij) {
      for (unsigned set = 1; set < (1u << planes.count); ++set) {
        if ((set & ~near) != 0u)
          continue;
        unsigned axes = 0u;
        bool distinct = true, onAPlane = false;
        Vec3<Real> rim = rij;
        for (int m = 0; m < planes.count; ++m) {
          if (((set >> m) & 1u) == 0u)
            continue;
          const int a = planes.axis[m];
          distinct = distinct && ((axes >> a) & 1u) == 0u;
          axes |= 1u << a;
          const Real h = xi[a] - planes.coordinate[m];
          onAPlane = onAPlane || std::fabs(h - rij[a]) <= tolerance; // x_j on the plane: its own image
          rim[a] = Real(2) * h - rij[a];
        }
        if (!distinct || onAPlane)
          continue;
        const Real r2 = norm2(rim);
        if (r2 > Real(0) && r2 < r2max)
          f(j, rim, r2, axes);
      }
    };
    nv.forEachNeighbour(i, [&](Index j, const Vec3<Real>& rij, Real r2) {
      const particles::ParticleKind kj = kind[j];
      if (kj == particles::ParticleKind::symmetry)
        return; // the reflections stand for the layer
      if (kj != particles::ParticleKind::fluid && planes.beyond(xi - rij, tolerance))
        return; // an explicit image: its partner's reflection stands for it
      f(j, rij, r2);
      images(j, rij);
    });
    images(i, Vec3<Real>{}); // x_i's own reflections (i is not its own neighbour)
  }

};

// The wrapped view (the boundary values (25), (27) have their own images of the fluid,
// BoundaryValues.hpp), or the view itself where it is not mirrored.
template <class Real, class NV> GCSPH_HD const NV& unmirrored(const MirroredNeighbourView<Real, NV>& v) { return v.nv; }
template <class NV> GCSPH_HD const NV& unmirrored(const NV& v) { return v; }

} // namespace gcsph::sph
