#pragma once
// The boundary values of one stage in ONE neighbour pass (issue 7): the wall and
// solid-surface pressure (25) (WallPressure.hpp) and the symmetry planes' p and u (27)
// (SymmetryBoundary.hpp). A boundary particle is either kind, both sum over the FLUID
// neighbours with the fluid-side B (FluidSideCorrection.hpp, its moments shared here), so
// one walk serves both: each particle accumulates the sums of its own kind and is finished
// by that kind's evaluator. The physics stays in the two files; this one only dispatches.
// Fluid particles skip the walk (runPairPass's `active`): during a stage the store is in
// cell order, fluid and boundary particles interleaved, so there is no contiguous boundary
// range to launch over (FluidSolver.hpp: the fluid-first order holds between steps only).
// Accumulators: 6 (fluid-side Binv) + 11 (25) + 16 (27) = 33, against 17 and 22 in two walks.
//
// Mirror images across the symmetry planes (MirrorPlanes.hpp; the solver's: the box faces of
// type symmetry): a symmetry plane stands for the mirrored fluid beyond it, so a boundary
// particle within R of such a plane also sums the images of its fluid neighbours there
// (position reflected, the same V, p and rho, u and lap^c u with the normal component
// negated), in the fluid-side B as in the sums of (25) and (27). Without them a wall
// particle on the edge of a wall and a symmetry plane fits (25) from the fluid of a
// quarter space, its slope along the plane's normal a one-sided extrapolation where the
// symmetry says it is 0: measured in tutorials/multiParticle's ring case (one ring, 6 mm
// box, Gamma 10, 2026-12-17) the top wall's particle on the x = 0 plane had p = -6.5 Pa
// where the fluid rising into that corner (a stagnation point) had +2 to +2.8 Pa, and the
// run stopped at 91.8 ms with -168 Pa there. A symmetry particle takes no images across a
// plane along its own normal (its own plane: the images would cancel the normal derivative
// that (27) solves for); across another plane (an edge of two planes) it does. A fluid
// neighbour's image lies within R only where the neighbour does (both on the fluid side of
// the plane), so the walk over the list finds every image.
#include "parallel/Exec.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/FluidSideCorrection.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/MirrorPlanes.hpp"
#include "sph/PairPass.hpp"
#include "sph/SymmetryBoundary.hpp"
#include "sph/WallPressure.hpp"

#include <cmath>

namespace gcsph::sph {

template <class Real, SphKernel K> struct BoundaryValuesEvaluator {
  using RealType = Real;
  using Wall = WallPressureEvaluator<Real, K>;
  using Symmetry = SymmetryBoundaryEvaluator<Real, K>;
  struct Accumulator {
    typename Wall::Sums wall;
    typename Symmetry::Sums symmetry;
    FluidSideMoments<Real> side;
    Vec3<Real> xi;     // with mirror planes near: the particle's position
    unsigned near;     // bit k: plane k's images are summed
    bool isWall;
    bool active;
  };

  Wall wall;         // kind, kernel and volumes are the same in both
  Symmetry symmetry;
  MirrorPlanes<Real> mirrors{};

  GCSPH_HD Accumulator begin(Index i) const
  {
    const particles::ParticleKind k = wall.in.kind[i];
    const bool isWall = Wall::handles(k);
    Accumulator acc{{}, {}, {}, {}, 0u, isWall, isWall || Symmetry::handles(k)};
    if (acc.active && mirrors.count > 0) {
      acc.xi = mirrors.positions[i];
      const Real reach = wall.kernel.supportRadius();
      const Vec3<Real> n = wall.in.normal[i];
      for (int m = 0; m < mirrors.count; ++m) {
        const int a = mirrors.axis[m];
        if (!isWall && std::fabs(n[a]) > Real(0.5)) // a symmetry particle's own plane
          continue;
        const Real h = acc.xi[a] - mirrors.coordinate[m];
        if (h < reach && h > -reach)
          acc.near |= 1u << m;
      }
    }
    return acc;
  }
  GCSPH_HD void pair(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r) const
  {
    if (!acc.active || wall.in.kind[j] != particles::ParticleKind::fluid)
      return;
    add(acc, j, rij, r, 0u);
    if (acc.near == 0u)
      return;
    const Real reach = wall.kernel.supportRadius();
    // Every non-empty set of near planes on distinct axes: the reflection in each plane,
    // in two planes (the image across an edge of two planes) and in three (a corner).
    for (unsigned set = 1; set < (1u << mirrors.count); ++set) {
      if ((set & ~acc.near) != 0u)
        continue;
      unsigned axes = 0u;
      bool distinct = true;
      Vec3<Real> image = rij; // x_i - x_j', x_j' = x_j reflected in the set's planes
      for (int m = 0; m < mirrors.count; ++m) {
        if ((set & (1u << m)) == 0u)
          continue;
        const int a = mirrors.axis[m];
        distinct = distinct && (axes & (1u << a)) == 0u;
        axes |= 1u << a;
        image[a] = Real(2) * (acc.xi[a] - mirrors.coordinate[m]) - rij[a];
      }
      if (!distinct) // both faces of one axis: a translation, not an image of this plane set
        continue;
      const Real r2 = norm2(image);
      if (r2 < reach * reach && r2 > Real(0))
        add(acc, j, image, std::sqrt(r2), axes);
    }
  }
  // Fluid neighbour j (mirrorAxes 0) or its image, reflected in the planes normal to the
  // axes of mirrorAxes (bit a: axis a).
  GCSPH_HD void add(Accumulator& acc, Index j, const Vec3<Real>& rij, Real r, unsigned mirrorAxes) const
  {
    const Real dw = wall.kernel.dwdr(r);
    acc.side.add(rij, r, dw, wall.volumes[j]);
    if (acc.isWall)
      wall.addFluidNeighbour(acc.wall, j, rij, r, dw, mirrorAxes);
    else
      symmetry.addFluidNeighbour(acc.symmetry, j, rij, r, dw, mirrorAxes);
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const
  {
    if (!acc.active)
      return;
    if (acc.isWall)
      wall.finishSums(i, acc.wall, acc.side);
    else
      symmetry.finishSums(i, acc.symmetry, acc.side);
  }
};

// (25) for the wall and solid-surface particles and (27) for the symmetry particles of
// `range`, in one pass; fluid particles are untouched. Same outputs as wallPressure() and
// symmetryBoundary() (both write their own `fellBack` entries: the arrays may be one).
// mirrors: the symmetry planes whose images are summed (see the header; default none).
template <class Real, SphKernel K, class NV>
void boundaryValues(const parallel::Exec& exec, const K& kernel, const NV& nv, parallel::Span<const Real> volumes,
                    const WallPressureInputs<Real>& wallIn, const SymmetryBoundaryInputs<Real>& symmetryIn,
                    ParticleRange range, const WallPressureOutput<Real>& wallOut,
                    const SymmetryBoundaryOutput<Real>& symmetryOut, const MirrorPlanes<Real>& mirrors = {})
{
  runPairPass(exec, nv, range,
              BoundaryValuesEvaluator<Real, K>{WallPressureEvaluator<Real, K>{kernel, volumes, wallIn, wallOut},
                                               SymmetryBoundaryEvaluator<Real, K>{kernel, volumes, symmetryIn, symmetryOut},
                                               mirrors});
}

} // namespace gcsph::sph
