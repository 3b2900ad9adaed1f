#pragma once
// The box's symmetry planes as mirrors (the solver's: the box faces of type symmetry, from
// FluidSolverSettings::symmetryFace): plane k is x[axis[k]] = coordinate[k], the fluid on its
// side sign(side[k]) (+1 for a lower face, -1 for an upper one). Read by the boundary
// values' mirror images (BoundaryValues.hpp) and by the mirror partners of the particles
// beyond a plane (MirrorPartners.hpp). count 0: none.
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"

namespace gcsph::sph {

template <class Real> struct MirrorPlanes {
  int count = 0;
  int axis[6]{};
  Real coordinate[6]{};
  Real side[6]{}; // +1: the fluid at x[axis] > coordinate; -1: below it
  parallel::Span<const Vec3<Real>> positions{}; // of every particle, as the neighbour list's

  // Reflects y into the fluid's side of every plane it lies beyond by more than tolerance
  // (in each of them, in the planes' order); whether it lay beyond any.
  GCSPH_HD bool reflectIntoTheBox(Vec3<Real>& y, Real tolerance) const
  {
    bool beyond = false;
    for (int m = 0; m < count; ++m) {
      const int a = axis[m];
      if ((y[a] - coordinate[m]) * side[m] < -tolerance) {
        y[a] = Real(2) * coordinate[m] - y[a];
        beyond = true;
      }
    }
    return beyond;
  }
};

} // namespace gcsph::sph
