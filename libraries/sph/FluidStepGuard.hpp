#pragma once
// The penetration guard of a step (NUMERICS.md 2.5: "fluid particles must never end up
// inside a wall"): after the position update and the shifting, a fluid particle that has
// come closer than `clearance` (delta0/4 in FluidSolver) to a non-periodic face of the
// domain box, or crossed it, is put back at that clearance, and an inward velocity
// component normal to that face is removed (an outward one is kept).
//
// Why a clearance and not only crossings: with one layer of boundary particles nothing in
// the scheme pushes a fluid particle away from a wall. Its corrected divergence (12) sees a
// one-sided support, so a particle moving towards the wall faster than its neighbours gets
// div u > 0 (sum_j V_j grad W_ij points into the fluid), expands, and its low pressure is
// mirrored onto the wall by (25), which pulls it further in. In the cavity at delta0 = 0.05
// this ran away within 0.1 s at the upper corners (rho/rho0 -> 0.9, then NaN); particles
// that got within ~delta0/10 of the wall blew up in a single step. The fluid lattice starts
// delta0/2 from the walls; the guard acts at half that distance.
//
// Each intervention is counted: the number of faces that acted is added to intervened[i], a
// running count per slot that the caller zeroes once and sums when it reports (the solver:
// at its diagnostics, so that a step has no host round trip for it); they are never silent.
// On periodic axes the position is wrapped into the box instead (PeriodicBox::wrap), which
// is no intervention.
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/PeriodicBox.hpp"

#include <cstdint>

namespace gcsph::sph {

template <class Real> struct FluidStepGuard {
  parallel::Span<const particles::ParticleKind> kind;
  PeriodicBox<Real> box; // non-periodic axes are walls (or symmetry planes) on both faces
  Real clearance;        // distance from the faces below which the guard acts
  parallel::Span<Vec3<Real>> position;
  parallel::Span<Vec3<Real>> velocity;
  parallel::Span<std::int32_t> intervened; // running count per slot, added to

  GCSPH_HD void operator()(Index i) const
  {
    std::int32_t count = 0;
    if (kind[i] == particles::ParticleKind::fluid) {
      Vec3<Real> x = box.wrap(position[i]);
      Vec3<Real> u = velocity[i];
      for (int a = 0; a < 3; ++a) {
        if (box.periodic[a])
          continue;
        const Real lo = box.lower[a];
        const Real hi = box.lower[a] + box.length[a];
        if (x[a] < lo + clearance) {
          x[a] = lo + clearance;
          if (u[a] < Real(0))
            u[a] = Real(0);
          ++count;
        } else if (x[a] > hi - clearance) {
          x[a] = hi - clearance;
          if (u[a] > Real(0))
            u[a] = Real(0);
          ++count;
        }
      }
      position[i] = x;
      velocity[i] = u;
    }
    intervened[i] += count;
  }
};

} // namespace gcsph::sph
