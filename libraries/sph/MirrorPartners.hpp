#pragma once
// Boundary particles beyond a symmetry plane and the particle they mirror (issues 5, 6; the
// paper is silent). gcsphMeshSolids places mirror images of a body's surface particles
// beyond the symmetry planes its end lies on (solids/SymmetryPlaneImages.hpp). An image's
// own (25) would be summed over a cut support: for a particle beyond the plane a fluid
// particle's mirror image can lie within R while the fluid particle does not, so the walk
// over the neighbour list (sph/BoundaryValues.hpp) misses it (the images 2.5 delta0 beyond
// the planes of tutorials/settlingCylinder -quick saw no fluid and kept p = 0 while their
// partners had +-0.89 Pa). So an image takes its partner's values instead, exactly as a
// mirror image must:
//   FindMirrorPartner   after each sort: for a boundary particle lying beyond a symmetry
//                       face of the box (on any axis, by more than a rounding tolerance),
//                       the particle of the same kind at its reflection (within `tolerance`),
//                       found in the cell list's cells around that point; -1 for none;
//                       with the axes along which the reflection flips vectors (flips);
//   CopyFromMirrorPartner  after each stage's boundary values: p and rho of the partner
//                       (the partner lies inside the box, so no copy reads another image),
//                       and the image's fallback flag cleared (it did not fall back);
//   CopyMirroredAcceleration  after each stage's pressure gradient: a = grad^c p / rho of
//                       the partner, reflected, which the fluid's L2 of (14) reads at every
//                       neighbour (ContinuityRate.hpp): an image's own, from a support mostly
//                       beyond the fluid, is one-sided or (where B fell back) raw.
// Velocities are not copied: an image's comes from its own rigid-body kinematics (33) or,
// for a wall's, from the fill (the wall's velocity reflected), exact either way.
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/CellGrid.hpp"
#include "sph/MirrorPlanes.hpp"

#include <cstdint>

namespace gcsph::sph {

// Whether a particle of this kind can have a mirror partner (boundary particles other than
// the symmetry layer, which lies on the planes).
GCSPH_HD inline bool mayHaveMirrorPartner(particles::ParticleKind k)
{
  return k != particles::ParticleKind::fluid && k != particles::ParticleKind::symmetry;
}

template <class Real> struct FindMirrorPartner {
  parallel::Span<const particles::ParticleKind> kind;
  MirrorPlanes<Real> planes;             // its positions: sorted, as at the cell list's build
  CellGrid<Real> grid;
  parallel::Span<const Index> cellStart; // the cell list's, cellCount + 1
  Real tolerance;                        // the largest distance of a partner from the reflection
  parallel::Span<Index> partner;
  parallel::Span<std::int32_t> flips;    // bit a: the reflection flips component a (MirrorPlanes.hpp)

  GCSPH_HD void operator()(Index i) const
  {
    partner[i] = -1;
    flips[i] = 0;
    const particles::ParticleKind k = kind[i];
    if (!mayHaveMirrorPartner(k))
      return;
    const parallel::Span<const Vec3<Real>> position = planes.positions;
    Vec3<Real> y = position[i];
    unsigned odd = 0;
    if (!planes.reflectIntoTheBox(y, tolerance, &odd))
      return;
    flips[i] = static_cast<std::int32_t>(odd);
    // The cells that [y - tolerance, y + tolerance] touches (at most two per axis).
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = grid.coordinate(a, y[a] - tolerance);
      hi[a] = grid.coordinate(a, y[a] + tolerance);
      if (lo[a] < 0) lo[a] = 0;
      if (hi[a] > grid.dims[a] - 1) hi[a] = grid.dims[a] - 1;
      if (hi[a] < lo[a]) hi[a] = lo[a]; // a periodic axis wrapped: one cell is enough at this tolerance
    }
    const Real tol2 = tolerance * tolerance;
    for (int cz = lo[2]; cz <= hi[2]; ++cz)
      for (int cy = lo[1]; cy <= hi[1]; ++cy)
        for (int cx = lo[0]; cx <= hi[0]; ++cx) {
          const std::uint32_t c = grid.linear(cx, cy, cz);
          for (Index j = cellStart[static_cast<Index>(c)]; j < cellStart[static_cast<Index>(c) + 1]; ++j)
            if (kind[j] == k && norm2(position[j] - y) <= tol2) {
              partner[i] = j;
              return;
            }
        }
  }
};

template <class Real> struct CopyFromMirrorPartner {
  parallel::Span<const Index> partner;
  parallel::Span<Real> p, rho;
  parallel::Span<std::int32_t> fellBack;

  GCSPH_HD void operator()(Index i) const
  {
    const Index j = partner[i];
    if (j < 0)
      return;
    p[i] = p[j];
    rho[i] = rho[j];
    fellBack[i] = 0;
  }
};

template <class Real> struct CopyMirroredAcceleration {
  parallel::Span<const Index> partner;
  parallel::Span<const std::int32_t> flips;
  parallel::Span<Vec3<Real>> accel;

  GCSPH_HD void operator()(Index i) const
  {
    const Index j = partner[i];
    if (j < 0)
      return;
    accel[i] = reflected(accel[j], static_cast<unsigned>(flips[i]));
  }
};

} // namespace gcsph::sph
