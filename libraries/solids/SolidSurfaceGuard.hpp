#pragma once
// The penetration guard at the bodies (NUMERICS.md 2.5: "fluid particles must never end up
// inside a wall or a solid"), the solids' part of the guard of a step (the box faces are
// sph::FluidStepGuard's). After the position update, the bodies' new pose (their surface
// particles at x^{n+1} with n^{n+1} and u^{n+1}) and the shifting, a fluid particle i is
// measured against its NEAREST solidSurface neighbour j (of the step's neighbour list, with
// the current positions):
//   d = (x_i - x_j) . n_j            the distance from j's tangent plane (n_j out of the body),
//   t^2 = |x_i - x_j|^2 - d^2        the offset along that plane.
// Where d < clearance (delta0/4 in CoupledSolver, the clearance of the box faces) and the
// particle lies over j's patch, t^2 <= dS_j, it is put back at the clearance along n_j,
//   x_i += (clearance - d) n_j,
// and its velocity INTO the body relative to the surface's own velocity (33) is removed:
//   w = (u_i - u_j) . n_j;  if w < 0: u_i -= w n_j
// (a body moving away keeps the fluid's relative outward motion; a body moving into the
// fluid carries the fluid's normal velocity up to its own). Each intervention is counted.
//
// Why the nearest surface particle and not the exact geometry: the kernels never see the
// shapes (geometry::Shape is host code), and on a surface sampled at delta0 the tangent
// plane of the nearest sample is the surface to O(delta0^2 / radius of curvature). The
// patch test keeps the plane from acting beyond the sample's footprint: a fluid particle
// level with a face of a cuboid but beside its edge (outside the body, at a lateral
// distance of more than about half a spacing) is not pushed; a particle that has crossed
// the surface lies over the patch of its nearest sample (the patches tile the surface:
// within a spacing of the sample, t^2 <= dS). Why a clearance and not only crossings: as at
// the walls (FluidStepGuard.hpp), one layer of surface particles does not push fluid
// away, and the fluid lattice starts delta0/2 from the bodies (FluidCarving.hpp).
//
// Two kernels, so that no thread reads a position another one writes: NearestSurface finds
// j (reads only), ApplySurfaceGuard moves the fluid particles (reads the surface particles,
// which it never writes).
#include "parallel/Exec.hpp"
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "parallel/Workspace.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/CsrNeighbourView.hpp"
#include "sph/PeriodicBox.hpp"

#include <cstdint>

namespace gcsph::solids {

template <class Real> struct SolidSurfaceGuardInputs {
  parallel::Span<const particles::ParticleKind> kind{};
  parallel::Span<const Vec3<Real>> normal{}; // unit, out of the body, of the surface particles
  parallel::Span<const Real> area{};         // dS of the surface particles
  Real clearance = Real(0);
};

// nearest[i]: the nearest solidSurface neighbour of fluid particle i, -1 for none (and for
// every particle that is not fluid).
template <class Real, class NV> struct NearestSurface {
  NV nv;
  parallel::Span<const particles::ParticleKind> kind;
  parallel::Span<std::int32_t> nearest;

  GCSPH_HD void operator()(Index i) const
  {
    std::int32_t best = -1;
    if (kind[i] == particles::ParticleKind::fluid) {
      Real bestR2 = Real(0);
      nv.forEachNeighbour(i, [&](Index j, const Vec3<Real>&, Real r2) {
        if (kind[j] != particles::ParticleKind::solidSurface)
          return;
        if (best < 0 || r2 < bestR2) {
          best = static_cast<std::int32_t>(j);
          bestR2 = r2;
        }
      });
    }
    nearest[i] = best;
  }
};

// Reads nearest[i], writes the intervention flag (1 or 0) back into it.
template <class Real> struct ApplySurfaceGuard {
  SolidSurfaceGuardInputs<Real> in;
  sph::PeriodicBox<Real> box;
  parallel::Span<Vec3<Real>> position;
  parallel::Span<Vec3<Real>> velocity;
  parallel::Span<std::int32_t> nearestThenFlag;

  GCSPH_HD void operator()(Index i) const
  {
    const std::int32_t j = nearestThenFlag[i];
    std::int32_t acted = 0;
    if (j >= 0) {
      const Vec3<Real> rij = box.minimumImage(position[i] - position[j]);
      const Vec3<Real> n = in.normal[j];
      const Real d = dot(rij, n);
      const Real t2 = norm2(rij) - d * d;
      if (d < in.clearance && t2 <= in.area[j]) {
        position[i] += (in.clearance - d) * n;
        const Real w = dot(velocity[i] - velocity[j], n);
        if (w < Real(0))
          velocity[i] -= w * n;
        acted = 1;
      }
    }
    nearestThenFlag[i] = acted;
  }
};

// Runs the guard over the n = nv.size() particles (every span in exec's memory space, n
// entries; nv's positions are `position`); scratch: n entries. Returns the number of
// fluid particles put back. Positions moved across a periodic face are not wrapped here
// (FluidStepGuard, which runs next, wraps them).
template <class Real>
Index solidSurfaceGuard(const parallel::Exec& exec, const sph::CsrNeighbourView<Real>& nv,
                        const SolidSurfaceGuardInputs<Real>& in, parallel::Span<Vec3<Real>> position,
                        parallel::Span<Vec3<Real>> velocity, parallel::Span<std::int32_t> scratch,
                        parallel::Workspace& ws);

extern template Index solidSurfaceGuard<float>(const parallel::Exec&, const sph::CsrNeighbourView<float>&,
                                               const SolidSurfaceGuardInputs<float>&, parallel::Span<Vec3<float>>,
                                               parallel::Span<Vec3<float>>, parallel::Span<std::int32_t>,
                                               parallel::Workspace&);
extern template Index solidSurfaceGuard<double>(const parallel::Exec&, const sph::CsrNeighbourView<double>&,
                                                const SolidSurfaceGuardInputs<double>&, parallel::Span<Vec3<double>>,
                                                parallel::Span<Vec3<double>>, parallel::Span<std::int32_t>,
                                                parallel::Workspace&);

} // namespace gcsph::solids
