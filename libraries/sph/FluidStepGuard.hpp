#pragma once
// The penetration guard of a step (NUMERICS.md 2.5: "fluid particles must never end up
// inside a wall"): after the position update and the shifting, a fluid particle that has
// reached or crossed a non-periodic face of the domain box is put back on the fluid side,
// `inset` (delta0/4) inside, and the velocity component normal to that face is removed.
// Each intervention is flagged (intervened[i] = number of faces that acted) so that the
// caller counts them and reports them; they are never silent. On periodic axes the
// position is wrapped into the box instead (PeriodicBox::wrap), which is no intervention.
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
  Real inset;
  parallel::Span<Vec3<Real>> position;
  parallel::Span<Vec3<Real>> velocity;
  parallel::Span<std::int32_t> intervened;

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
        if (x[a] <= lo) {
          x[a] = lo + inset;
          u[a] = Real(0);
          ++count;
        } else if (x[a] >= hi) {
          x[a] = hi - inset;
          u[a] = Real(0);
          ++count;
        }
      }
      position[i] = x;
      velocity[i] = u;
    }
    intervened[i] = count;
  }
};

} // namespace gcsph::sph
