// Kernel source (KERNEL_SOURCES): compiled by nvcc when the CUDA back-end is built.
#include "sph/NeighbourSearch.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gcsph::sph {

namespace {
template <class Real>
struct Displacement2 {
  PeriodicBox<Real> box;
  parallel::Span<const Vec3<Real>> now;
  parallel::Span<const Vec3<Real>> then;
  // +inf for a non-finite move: a max reduction keeps it (a NaN would be dropped by the
  // comparisons of the fold, depending on where it falls).
  GCSPH_HD Real operator()(Index i) const
  {
    const Real d2 = norm2(box.minimumImage(now[i] - then[i]));
    return d2 == d2 ? d2 : Real(INFINITY);
  }
};
}  // namespace

template <class Real>
NeighbourSearch<Real>::NeighbourSearch(const parallel::Exec& exec, const PeriodicBox<Real>& box, Real supportRadius,
                                       Real skinFraction, int cellsPerSupport, NeighbourListLayout layout)
  : exec_(exec),
    ws_(exec.backend),
    cells_(exec.backend, CellGrid<Real>::make(box, supportRadius, skinFraction, cellsPerSupport)),
    csr_(exec.backend, layout),
    atSort_(exec.backend)
{
}

template <class Real>
parallel::Span<const Index> NeighbourSearch<Real>::sort(parallel::Span<const Vec3<Real>> positions,
                                                         parallel::Span<const particles::ParticleKind> fluidFirst)
{
  sorted_ = false;
  cells_.build(exec_, positions, ws_, fluidFirst);
  atSort_.resize(positions.size());
  parallel::gather(exec_, positions, cells_.permutation(), atSort_.view());
  sorted_ = true;
  return cells_.permutation();
}

template <class Real>
Real NeighbourSearch<Real>::maxMove2(parallel::Span<const Vec3<Real>> sortedPositions)
{
  if (!sorted_ || sortedPositions.size() != atSort_.size()) return Real(INFINITY);
  if (sortedPositions.size() == 0) return Real(0);
  return parallel::reduceMax<Real>(exec_, sortedPositions.size(),
                                   Displacement2<Real>{grid().box, sortedPositions, atSort_.cview()}, ws_);
}

template <class Real>
bool NeighbourSearch<Real>::needsResort(parallel::Span<const Vec3<Real>> sortedPositions)
{
  const Real half = Real(0.5) * grid().skin();
  return !(maxMove2(sortedPositions) <= half * half);  // a NaN moves infinitely: a sort reports it
}

template <class Real>
Real NeighbourSearch<Real>::maxDisplacementSinceSort(parallel::Span<const Vec3<Real>> sortedPositions)
{
  return std::sqrt(maxMove2(sortedPositions));
}

template <class Real>
CellWalkView<Real> NeighbourSearch<Real>::cellWalk(parallel::Span<const Vec3<Real>> sortedPositions) const
{
  return cells_.view(sortedPositions);
}

template <class Real>
const CsrNeighbourList<Real>& NeighbourSearch<Real>::buildCsr(parallel::Span<const Vec3<Real>> sortedPositions,
                                                              bool specialise)
{
  csr_.build(exec_, cells_.view(sortedPositions), ws_, specialise);
  return csr_;
}

template <class Real>
CsrNeighbourView<Real> NeighbourSearch<Real>::csr(parallel::Span<const Vec3<Real>> sortedPositions) const
{
  return csr_.view(sortedPositions);
}

template class NeighbourSearch<float>;
template class NeighbourSearch<double>;

}  // namespace gcsph::sph
