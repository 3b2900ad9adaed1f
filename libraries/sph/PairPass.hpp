#pragma once
// runPairPass: the one generic neighbour loop that every operator of this folder uses
// (STYLE.md, "Physics as small evaluators": the evaluator holds only the physics, the
// loop is written once). For each particle i of the range it calls
//   Acc acc = eval.begin(i);
//   eval.pair(acc, i, j, rij, r)   for every neighbour j with 0 < r < R (rij = x_i - x_j),
//   eval.finish(i, acc);
// on the execution space of exec. A neighbour at r = 0 (coincident particles) is skipped:
// e_ij and every operator of NUMERICS.md are undefined there.
// The neighbour view NV follows the contract of the neighbour search (forEachNeighbour).
// An accumulator with a bool member `active` that begin() sets false (a particle the pass
// does not compute: a fluid particle in a boundary pass) skips the neighbour loop; finish()
// is still called. Measured (tests/benchmarks/RESULTS.md, 2026-12-16): without the skip the
// boundary passes (25) and (27) walked every fluid particle's ~100 neighbours for nothing
// and cost as much as a fluid pass.
// A neighbour view may hand a neighbour on with a fourth argument, the axes along which it
// is a mirror image (MirroredNeighbourView.hpp): an evaluator whose pair reads vectors of j
// has pairMirrored(acc, i, j, rij, r, axes), which reflects them; the others' pair serves.
#include "parallel/Exec.hpp"
#include "parallel/Macros.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/Vec3.hpp"
#include "sph/ParticleRange.hpp"

#include <cmath>

namespace gcsph::sph {

namespace detail {
template <class Eval, class NV>
struct PairPassFunctor {
  Eval eval;
  NV nv;
  Index begin;

  GCSPH_HD void operator()(Index k) const
  {
    using Real = typename Eval::RealType;
    const Index i = begin + k;
    typename Eval::Accumulator acc = eval.begin(i);
    bool walk = true;
    if constexpr (requires { bool(acc.active); })
      walk = acc.active;
    if (walk)
      nv.forEachNeighbour(i, [&](Index j, const Vec3<Real>& rij, Real r2, unsigned mirrorAxes = 0u) {
        if (!(r2 > Real(0)))
          return;
        if constexpr (requires { eval.pairMirrored(acc, i, j, rij, r2, mirrorAxes); }) {
          if (mirrorAxes != 0u) {
            eval.pairMirrored(acc, i, j, rij, std::sqrt(r2), mirrorAxes);
            return;
          }
        }
        eval.pair(acc, i, j, rij, std::sqrt(r2));
      });
    eval.finish(i, acc);
  }
};
}  // namespace detail

template <class Eval, class NV>
void runPairPass(const parallel::Exec& exec, const NV& nv, ParticleRange range, const Eval& eval)
{
  parallel::parallelFor(exec, range.size(), detail::PairPassFunctor<Eval, NV>{eval, nv, range.begin});
}

}  // namespace gcsph::sph
