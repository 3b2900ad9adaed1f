// Kernel source (KERNEL_SOURCES): compiled by nvcc when the CUDA back-end is built.
#include "sph/CellList.hpp"

#include "parallel/Atomic.hpp"
#include "parallel/ParallelFor.hpp"
#include "sph/SortByCell.hpp"

#include <stdexcept>
#include <string>

namespace gcsph::sph {

namespace {
struct CountPerCell {
  parallel::Span<const std::uint32_t> keys;
  parallel::Span<Index> counts;
  GCSPH_HD void operator()(Index i) const { parallel::atomicAdd(&counts[static_cast<Index>(keys[i])], Index(1)); }
};
}  // namespace

template <class Real>
CellList<Real>::CellList(parallel::Backend space, const CellGrid<Real>& grid)
  : grid_(grid), keys_(space), permutation_(space), cellStart_(space)
{
}

template <class Real>
void CellList<Real>::build(const parallel::Exec& exec, parallel::Span<const Vec3<Real>> positions,
                           parallel::Workspace& ws, parallel::Span<const particles::ParticleKind> fluidFirst)
{
  const Index n = positions.size();
  keys_.resize(n);
  permutation_.resize(n);
  try {
    sortByCell(exec, grid_, positions, keys_.view(), permutation_.view(), ws, fluidFirst);
  } catch (...) {
    keys_.resize(0);
    permutation_.resize(0);
    cellStart_.resize(0);
    throw;
  }
  // counts[c] = particles in cell c; the extra last entry (0) makes the scan's output end
  // with cellStart[cellCount] = n.
  const Index cells = grid_.cellCount();
  cellStart_.resize(cells + 1);
  parallel::fill(exec, cellStart_.view(), Index(0));
  parallel::parallelFor(exec, n, CountPerCell{keys_.cview(), cellStart_.view()});
  parallel::exclusiveScan(exec, cellStart_.cview(), cellStart_.view(), ws);
}

template <class Real>
CellWalkView<Real> CellList<Real>::view(parallel::Span<const Vec3<Real>> sortedPositions) const
{
  if (sortedPositions.size() != size())
    throw std::invalid_argument("CellList::view: " + std::to_string(sortedPositions.size()) +
                                " positions given, but the list was built for " + std::to_string(size()) +
                                " particles; rebuild it after adding or removing particles");
  CellWalkView<Real> v;
  v.grid = grid_;
  v.positions = sortedPositions;
  v.keys = keys_.view();
  v.cellStart = cellStart_.view();
  v.radius2 = grid_.supportRadius * grid_.supportRadius;
  return v;
}

template class CellList<float>;
template class CellList<double>;

}  // namespace gcsph::sph
