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
  parallel::Span<const Index> counts;  // empty for rows
  parallel::Span<Index> indices;
  GCSPH_HD void operator()(Index i) const
  {
    const NeighbourRow row = NeighbourRow::of(i, offsets, counts);
    Index k = row.first;
    const Index stride = row.stride;
    const parallel::Span<Index> out = indices;
    walk.forEachNeighbour(i, [&k, stride, out](Index j, const auto&, auto) {
      out[k] = j;
      k += stride;
    });
  }
};

// Slices: entries of slice s = its longest row times the slice width, into sizes[s]
// (saturated at the Index range, so that the padded total's check refuses it).
struct SliceEntries {
  parallel::Span<const Index> counts;
  parallel::Span<Index> sizes;
  GCSPH_HD void operator()(Index s) const
  {
    const Index begin = s * NeighbourRow::sliceWidth;
    const Index end = begin + NeighbourRow::sliceWidth < counts.size() ? begin + NeighbourRow::sliceWidth : counts.size();
    Index longest = 0;
    for (Index i = begin; i < end; ++i)
      longest = counts[i] > longest ? counts[i] : longest;
    constexpr Index most = std::numeric_limits<Index>::max() / NeighbourRow::sliceWidth;
    sizes[s] = longest > most ? std::numeric_limits<Index>::max() : longest * NeighbourRow::sliceWidth;
  }
};
}  // namespace

template <class Real>
CsrNeighbourList<Real>::CsrNeighbourList(parallel::Backend space, NeighbourListLayout layout)
    : layout_(layout), offsets_(space), indices_(space), counts_(space)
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
  size_ = 0;
  try {
    if (layout_ == NeighbourListLayout::rows) {
      offsets_.resize(n + 1);
      counts_.resize(0);
      // Pass 1: counts into offsets[0..n), offsets[n] = 0, so that the in-place exclusive
      // scan leaves offsets[n] = total.
      parallel::fill(exec, parallel::Span<Index>{offsets_.data() + n, 1}, Index(0));
      parallel::parallelFor(exec, n, CountNeighbours<Walk>{walk, offsets_.view()});
      pairs_ = checkedPairCount(
          parallel::reduceSum<std::int64_t>(exec, n, Widen{parallel::Span<const Index>{offsets_.data(), n}}, ws), n);
      parallel::exclusiveScan(exec, offsets_.cview(), offsets_.view(), ws);
      // Pass 2: fill (1/8 headroom on growth: the pair count drifts up as the flow clusters).
      indices_.resizeForRefill(pairs_);
    } else {
      const Index slices = (n + NeighbourRow::sliceWidth - 1) / NeighbourRow::sliceWidth;
      counts_.resize(n);
      offsets_.resize(slices + 1);
      parallel::parallelFor(exec, n, CountNeighbours<Walk>{walk, counts_.view()});
      pairs_ = checkedPairCount(parallel::reduceSum<std::int64_t>(exec, n, Widen{counts_.cview()}, ws), n);
      // Each slice's entries (its longest row, padded to the width), then their starts.
      parallel::fill(exec, parallel::Span<Index>{offsets_.data() + slices, 1}, Index(0));
      parallel::parallelFor(exec, slices, SliceEntries{counts_.cview(), offsets_.view()});
      // The padded total must also fit int32 (with a slice width to spare: the row ends).
      const std::int64_t padded = parallel::reduceSum<std::int64_t>(
          exec, slices, Widen{parallel::Span<const Index>{offsets_.data(), slices}}, ws);
      checkedPairCount(padded + NeighbourRow::sliceWidth, n);
      parallel::exclusiveScan(exec, offsets_.cview(), offsets_.view(), ws);
      indices_.resizeForRefill(static_cast<Index>(padded));
    }
  } catch (...) {
    pairs_ = 0;
    offsets_.resize(0);
    indices_.resize(0);
    counts_.resize(0);
    throw;
  }
  parallel::parallelFor(exec, n, FillNeighbours<Walk>{walk, offsets_.cview(), counts_.cview(), indices_.view()});
  size_ = n;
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
  v.counts = counts_.view();
  return v;
}

template <class Real>
std::vector<Index> CsrNeighbourList<Real>::neighbourCounts() const
{
  if (layout_ == NeighbourListLayout::slices)
    return counts_.toHost();
  const std::vector<Index> offsets = offsets_.toHost();
  std::vector<Index> counts(static_cast<std::size_t>(size_));
  for (std::size_t i = 0; i < counts.size(); ++i)
    counts[i] = offsets[i + 1] - offsets[i];
  return counts;
}

template class CsrNeighbourList<float>;
template class CsrNeighbourList<double>;

}  // namespace gcsph::sph
