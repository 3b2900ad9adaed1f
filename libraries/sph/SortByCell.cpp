// Kernel source (KERNEL_SOURCES): compiled by nvcc when the CUDA back-end is built.
#include "sph/SortByCell.hpp"

#include "parallel/ParallelFor.hpp"
#include "sph/DomainCheck.hpp"

#include <stdexcept>
#include <string>

namespace gcsph::sph {

namespace {
template <class Real>
struct ComputeKeys {
  CellGrid<Real> grid;
  parallel::Span<const Vec3<Real>> positions;
  parallel::Span<std::uint32_t> keys;
  GCSPH_HD void operator()(Index i) const { keys[i] = grid.key(positions[i]); }
};
}  // namespace

template <class Real>
void sortByCell(const parallel::Exec& exec, const CellGrid<Real>& grid, parallel::Span<const Vec3<Real>> positions,
                parallel::Span<std::uint32_t> keys, parallel::Span<Index> permutation, parallel::Workspace& ws)
{
  const Index n = positions.size();
  if (keys.size() != n || permutation.size() != n)
    throw std::invalid_argument("sortByCell: keys (" + std::to_string(keys.size()) + ") and permutation (" +
                                std::to_string(permutation.size()) + ") must have one entry per particle (" +
                                std::to_string(n) + ")");
  parallel::parallelFor(exec, n, ComputeKeys<Real>{grid, positions, keys});
  checkDomain(exec, grid, parallel::Span<const std::uint32_t>(keys), positions, ws);
  parallel::iota(exec, permutation);
  // Keys are < cellCount (checkDomain ruled out invalidKey): sort only the bits they use.
  int keyBits = 1;
  while (keyBits < 32 && (std::uint64_t(1) << keyBits) < static_cast<std::uint64_t>(grid.cellCount())) ++keyBits;
  parallel::stableSortByKey(exec, keys, permutation, ws, keyBits);
}

template void sortByCell<float>(const parallel::Exec&, const CellGrid<float>&, parallel::Span<const Vec3<float>>,
                                parallel::Span<std::uint32_t>, parallel::Span<Index>, parallel::Workspace&);
template void sortByCell<double>(const parallel::Exec&, const CellGrid<double>&, parallel::Span<const Vec3<double>>,
                                 parallel::Span<std::uint32_t>, parallel::Span<Index>, parallel::Workspace&);

}  // namespace gcsph::sph
