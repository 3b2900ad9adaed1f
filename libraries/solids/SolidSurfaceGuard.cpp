// The launcher of SolidSurfaceGuard.hpp (a kernel source: nvcc compiles it with CUDA on).
#include "solids/SolidSurfaceGuard.hpp"

#include "parallel/ParallelFor.hpp"
#include "parallel/Reduce.hpp"

#include <stdexcept>
#include <string>

namespace gcsph::solids {

namespace {

void needSize(Index got, Index n, const char* what)
{
  if (got != n)
    throw std::invalid_argument(std::string("solidSurfaceGuard: ") + what + " has " + std::to_string(got) +
                                " entries for " + std::to_string(n) + " particles");
}

struct CountFlags {
  parallel::Span<const std::int32_t> flag;
  GCSPH_HD Index operator()(Index i) const { return flag[i]; }
};

} // namespace

template <class Real>
Index solidSurfaceGuard(const parallel::Exec& exec, const sph::CsrNeighbourView<Real>& nv,
                        const SolidSurfaceGuardInputs<Real>& in, parallel::Span<Vec3<Real>> position,
                        parallel::Span<Vec3<Real>> velocity, parallel::Span<std::int32_t> scratch,
                        parallel::Workspace& ws)
{
  const Index n = nv.size();
  needSize(in.kind.size(), n, "kind");
  needSize(in.normal.size(), n, "normal");
  needSize(in.area.size(), n, "area");
  needSize(position.size(), n, "position");
  needSize(velocity.size(), n, "velocity");
  needSize(scratch.size(), n, "scratch");
  if (nv.positions.data() != position.data())
    throw std::invalid_argument("solidSurfaceGuard: the neighbour view must read the positions it moves");
  parallel::parallelFor(exec, n, NearestSurface<Real, sph::CsrNeighbourView<Real>>{nv, in.kind, scratch});
  parallel::parallelFor(exec, n, ApplySurfaceGuard<Real>{in, nv.box, position, velocity, scratch});
  return parallel::reduceSum<Index>(exec, n, CountFlags{scratch}, ws);
}

template Index solidSurfaceGuard<float>(const parallel::Exec&, const sph::CsrNeighbourView<float>&,
                                        const SolidSurfaceGuardInputs<float>&, parallel::Span<Vec3<float>>,
                                        parallel::Span<Vec3<float>>, parallel::Span<std::int32_t>,
                                        parallel::Workspace&);
template Index solidSurfaceGuard<double>(const parallel::Exec&, const sph::CsrNeighbourView<double>&,
                                         const SolidSurfaceGuardInputs<double>&, parallel::Span<Vec3<double>>,
                                         parallel::Span<Vec3<double>>, parallel::Span<std::int32_t>,
                                         parallel::Workspace&);

} // namespace gcsph::solids
