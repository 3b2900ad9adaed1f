// Kernel source (KERNEL_SOURCES): compiled by nvcc when the CUDA back-end is built.
#include "sph/DomainCheck.hpp"

#include "parallel/DeviceMemory.hpp"

namespace gcsph::sph {

namespace {
struct CountInvalid {
  parallel::Span<const std::uint32_t> keys;
  GCSPH_HD Index operator()(Index i) const { return keys[i] == CellGrid<float>::invalidKey ? 1 : 0; }
};
struct FirstInvalid {
  parallel::Span<const std::uint32_t> keys;
  GCSPH_HD Index operator()(Index i) const { return keys[i] == CellGrid<float>::invalidKey ? i : keys.size(); }
};
}  // namespace

template <class Real>
void checkDomain(const parallel::Exec& exec, const CellGrid<Real>& grid, parallel::Span<const std::uint32_t> keys,
                 parallel::Span<const Vec3<Real>> positions, parallel::Workspace& ws)
{
  const Index n = keys.size();
  if (n == 0) return;
  const Index bad = parallel::reduceSum<Index>(exec, n, CountInvalid{keys}, ws);
  if (bad == 0) return;
  const Index first = parallel::reduceMin<Index>(exec, n, FirstInvalid{keys}, ws);
  Vec3<Real> x{};
  parallel::copyBytes(parallel::Backend::cpu, &x, exec.backend, positions.data() + first, sizeof(x));
  std::array<double, 3> lower{}, upper{};
  for (int k = 0; k < 3; ++k) {
    lower[k] = static_cast<double>(grid.origin[k]);
    upper[k] = static_cast<double>(grid.origin[k]) + static_cast<double>(grid.cellSize[k]) * grid.dims[k];
  }
  throw DomainCheckError(bad, first, {double(x.x), double(x.y), double(x.z)}, lower, upper);
}

template void checkDomain<float>(const parallel::Exec&, const CellGrid<float>&, parallel::Span<const std::uint32_t>,
                                 parallel::Span<const Vec3<float>>, parallel::Workspace&);
template void checkDomain<double>(const parallel::Exec&, const CellGrid<double>&, parallel::Span<const std::uint32_t>,
                                  parallel::Span<const Vec3<double>>, parallel::Workspace&);

}  // namespace gcsph::sph
