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
// key -> 2 key + (kind != fluid), and back after the sort.
struct AppendKindBit {
  parallel::Span<const particles::ParticleKind> kind;
  parallel::Span<std::uint32_t> keys;
  GCSPH_HD void operator()(Index i) const
  {
    keys[i] = 2u * keys[i] + (kind[i] != particles::ParticleKind::fluid ? 1u : 0u);
  }
};
struct DropKindBit {
  parallel::Span<std::uint32_t> keys;
  GCSPH_HD void operator()(Index i) const { keys[i] >>= 1; }
};
}  // namespace

template <class Real>
void sortByCell(const parallel::Exec& exec, const CellGrid<Real>& grid, parallel::Span<const Vec3<Real>> positions,
                parallel::Span<std::uint32_t> keys, parallel::Span<Index> permutation, parallel::Workspace& ws,
                parallel::Span<const particles::ParticleKind> fluidFirst)
{
  const Index n = positions.size();
  if (keys.size() != n || permutation.size() != n)
    throw std::invalid_argument("sortByCell: keys (" + std::to_string(keys.size()) + ") and permutation (" +
                                std::to_string(permutation.size()) + ") must have one entry per particle (" +
                                std::to_string(n) + ")");
  const bool withKinds = fluidFirst.size() > 0;
  if (withKinds && fluidFirst.size() != n)
    throw std::invalid_argument("sortByCell: " + std::to_string(fluidFirst.size()) + " kinds for " +
                                std::to_string(n) + " particles");
  const std::uint64_t cells = static_cast<std::uint64_t>(grid.cellCount());
  if (withKinds && 2 * cells > (std::uint64_t(1) << 32))
    throw std::invalid_argument("sortByCell: " + std::to_string(cells) +
                                " cells leave no key bit for the fluid-first order (at most 2^31 cells)");
  parallel::parallelFor(exec, n, ComputeKeys<Real>{grid, positions, keys});
  checkDomain(exec, grid, parallel::Span<const std::uint32_t>(keys), positions, ws);
  parallel::iota(exec, permutation);
  // Keys are < cellCount (checkDomain ruled out invalidKey): sort only the bits they use.
  const std::uint64_t range = withKinds ? 2 * cells : cells;
  int keyBits = 1;
  while (keyBits < 32 && (std::uint64_t(1) << keyBits) < range) ++keyBits;
  if (withKinds)
    parallel::parallelFor(exec, n, AppendKindBit{fluidFirst, keys});
  parallel::stableSortByKey(exec, keys, permutation, ws, keyBits);
  if (withKinds)
    parallel::parallelFor(exec, n, DropKindBit{keys});
}

template void sortByCell<float>(const parallel::Exec&, const CellGrid<float>&, parallel::Span<const Vec3<float>>,
                                parallel::Span<std::uint32_t>, parallel::Span<Index>, parallel::Workspace&,
                                parallel::Span<const particles::ParticleKind>);
template void sortByCell<double>(const parallel::Exec&, const CellGrid<double>&, parallel::Span<const Vec3<double>>,
                                 parallel::Span<std::uint32_t>, parallel::Span<Index>, parallel::Workspace&,
                                 parallel::Span<const particles::ParticleKind>);

}  // namespace gcsph::sph
