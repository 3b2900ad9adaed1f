// Kernel source (KERNEL_SOURCES): compiled by nvcc when the CUDA back-end is built.
#include "sph/CsrNeighbourList.hpp"

#include "core/Error.hpp"
#include "parallel/ParallelFor.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace gcsph::sph {

namespace {
template <class Walk>
struct CountNeighbours {
  Walk walk;
  parallel::Span<Index> counts;
  GCSPH_HD void operator()(Index i) const
  {
    Index c = 0;
    walk.forEachNeighbour(i, [&c](Index, const auto&, auto) { ++c; });
    counts[i] = c;
  }
};

struct Widen {
  parallel::Span<const Index> counts;
  GCSPH_HD std::int64_t operator()(Index i) const { return static_cast<std::int64_t>(counts[i]); }
};

template <class Walk>
struct FillNeighbours {
  Walk walk;
  parallel::Span<const Index> offsets;
  parallel::Span<Index> indices;
  GCSPH_HD void operator()(Index i) const
  {
    Index k = offsets[i];
    const parallel::Span<Index> out = indices;
    walk.forEachNeighbour(i, [&k, out](Index j, const auto&, auto) { out[k++] = j; });
  }
};
}  // namespace

template <class Real>
CsrNeighbourList<Real>::CsrNeighbourList(parallel::Backend space) : offsets_(space), indices_(space)
{
}

template <class Real>
void CsrNeighbourList<Real>::build(const parallel::Exec& exec, const CellWalkView<Real>& walk,
                                   parallel::Workspace& ws, bool specialise)
{
  if (specialise && !walk.grid.box.anyPeriodic())
    buildWith(exec, walk.withoutPeriodicAxes(), ws);
  else
    buildWith(exec, walk, ws);
}

template <class Real>
template <class Walk>
void CsrNeighbourList<Real>::buildWith(const parallel::Exec& exec, const Walk& walk, parallel::Workspace& ws)
{
  const Index n = walk.size();
  box_ = walk.grid.box;
  offsets_.resize(n + 1);
  // Pass 1: counts into offsets[0..n), offsets[n] = 0, so that the in-place exclusive scan
  // leaves offsets[n] = total.
  parallel::fill(exec, parallel::Span<Index>{offsets_.data() + n, 1}, Index(0));
  parallel::parallelFor(exec, n, CountNeighbours<Walk>{walk, offsets_.view()});
  const std::int64_t total =
      parallel::reduceSum<std::int64_t>(exec, n, Widen{parallel::Span<const Index>{offsets_.data(), n}}, ws);
  try {
    pairs_ = checkedPairCount(total, n);
  } catch (...) {
    pairs_ = 0;
    offsets_.resize(0);
    indices_.resize(0);
    throw;
  }
  parallel::exclusiveScan(exec, offsets_.cview(), offsets_.view(), ws);
  // Pass 2: fill (1/8 headroom on growth: the pair count drifts up as the flow clusters).
  indices_.resizeForRefill(pairs_);
  parallel::parallelFor(exec, n, FillNeighbours<Walk>{walk, offsets_.cview(), indices_.view()});
}

template <class Real>
Index CsrNeighbourList<Real>::checkedPairCount(std::int64_t total, Index particles)
{
  if (total > static_cast<std::int64_t>(std::numeric_limits<Index>::max()))
    throw core::Error("neighbour list: " + std::to_string(total) + " neighbour pairs for " + std::to_string(particles) +
                      " particles exceed the 2^31 - 1 that int32 offsets can address; use fewer particles per "
                      "device or a smaller support radius, or run with the cell walk instead of a stored list");
  return static_cast<Index>(total);
}

template <class Real>
CsrNeighbourView<Real> CsrNeighbourList<Real>::view(parallel::Span<const Vec3<Real>> sortedPositions) const
{
  if (sortedPositions.size() != size())
    throw std::invalid_argument("CsrNeighbourList::view: " + std::to_string(sortedPositions.size()) +
                                " positions given, but the list was built for " + std::to_string(size()) +
                                " particles; rebuild it after the particles change");
  CsrNeighbourView<Real> v;
  v.box = box_;
  v.positions = sortedPositions;
  v.offsets = offsets_.view();
  v.indices = indices_.view();
  return v;
}

template class CsrNeighbourList<float>;
template class CsrNeighbourList<double>;

}  // namespace gcsph::sph
