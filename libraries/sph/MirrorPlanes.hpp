#pragma once
// The box's symmetry planes as mirrors (the solver's: the box faces of type symmetry, from
// FluidSolverSettings::symmetryFace): plane k is x[axis[k]] = coordinate[k], the fluid on its
// side sign(side[k]) (+1 for a lower face, -1 for an upper one). Read by the boundary
// values' mirror images (BoundaryValues.hpp) and by the mirror partners of the particles
// beyond a plane (MirrorPartners.hpp). count 0: none.
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"

#include <array>

namespace gcsph::sph {

// v with its components along the axes of `axes` (bit a) negated: a vector's mirror image.
template <class Real> GCSPH_HD inline Vec3<Real> reflected(Vec3<Real> v, unsigned axes)
{
  for (int a = 0; a < 3; ++a)
    if ((axes >> a) & 1u)
      v[a] = -v[a];
  return v;
}

template <class Real> struct MirrorPlanes {
  int count = 0;
  int axis[6]{};
  Real coordinate[6]{};
  Real side[6]{}; // +1: the fluid at x[axis] > coordinate; -1: below it
  parallel::Span<const Vec3<Real>> positions{}; // of every particle, as the neighbour list's

  // Whether y lies beyond any plane (on its side away from the fluid) by more than tolerance.
  GCSPH_HD bool beyond(const Vec3<Real>& y, Real tolerance) const
  {
    for (int m = 0; m < count; ++m)
      if ((y[axis[m]] - coordinate[m]) * side[m] < -tolerance)
        return true;
    return false;
  }

  // Reflects y into the fluid's side of every plane it lies beyond by more than tolerance,
  // again until it lies beyond none (an image of an image in a slab thinner than the
  // support, geometry/WallImages.hpp, needs two reflections; at most 8 passes); whether it
  // lay beyond any. flips (if given): bit a set where an odd number of the reflections was
  // along axis a (a vector's component a then changes sign between y and the result).
  GCSPH_HD bool reflectIntoTheBox(Vec3<Real>& y, Real tolerance, unsigned* flips = nullptr) const
  {
    bool beyond = false;
    unsigned odd = 0;
    for (int pass = 0; pass < 8; ++pass) {
      bool moved = false;
      for (int m = 0; m < count; ++m) {
        const int a = axis[m];
        if ((y[a] - coordinate[m]) * side[m] < -tolerance) {
          y[a] = Real(2) * coordinate[m] - y[a];
          odd ^= 1u << a;
          moved = true;
        }
      }
      if (!moved)
        break;
      beyond = true;
    }
    if (flips)
      *flips = odd;
    return beyond;
  }
};

// The planes of the faces flagged in symmetryFace (xMin, xMax, yMin, yMax, zMin, zMax) of the
// box [lower, upper]; positions empty (the caller sets them where it reads them).
template <class Real>
MirrorPlanes<Real> mirrorPlanesOf(const std::array<bool, 6>& symmetryFace, const Vec3<double>& lower,
                                  const Vec3<double>& upper)
{
  MirrorPlanes<Real> m;
  for (int f = 0; f < 6; ++f) {
    if (!symmetryFace[static_cast<std::size_t>(f)])
      continue;
    const int a = f / 2;
    m.axis[m.count] = a;
    m.coordinate[m.count] = static_cast<Real>(f % 2 == 0 ? lower[a] : upper[a]);
    m.side[m.count] = f % 2 == 0 ? Real(1) : Real(-1);
    ++m.count;
  }
  return m;
}

} // namespace gcsph::sph
