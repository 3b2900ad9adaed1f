// The launcher of SurfaceTraction.hpp (a kernel source: nvcc compiles it with CUDA on).
#include "solids/SurfaceTraction.hpp"

#include <stdexcept>
#include <string>

namespace gcsph::solids {

namespace {
void needSize(Index got, Index n, const char* what)
{
  if (got != n)
    throw std::invalid_argument(std::string("sumSurfaceTractions: ") + what + " has " + std::to_string(got) +
                                " entries for " + std::to_string(n) + " particles");
}
}  // namespace

template <class Real>
Index sumSurfaceTractions(const parallel::Exec& exec, Index n, const SurfaceTractionInputs<Real>& in,
                          parallel::Span<const Vec3d> centres, const sph::PeriodicBox<Real>& box,
                          parallel::SumByKey& sum, parallel::Span<BodyLoadSums> out)
{
  needSize(in.kind.size(), n, "kind");
  needSize(in.bodyId.size(), n, "bodyId");
  needSize(in.position.size(), n, "position");
  needSize(in.normal.size(), n, "normal");
  needSize(in.area.size(), n, "area");
  needSize(in.p.size(), n, "p");
  needSize(in.rho.size(), n, "rho");
  needSize(in.gradU.size(), n, "gradU");
  const auto bodies = static_cast<std::uint32_t>(centres.size());
  sph::PeriodicBox<double> boxD;
  boxD.lower = box.lower.template cast<double>();
  boxD.length = box.length.template cast<double>();
  for (int k = 0; k < 3; ++k)
    boxD.periodic[k] = box.periodic[k];
  sum(exec, n, bodies + 1, SurfaceBodyKey{in.kind, in.bodyId, bodies}, SurfaceTraction<Real>{in, centres, boxD}, out);
  return sum.counts()[bodies];
}

template Index sumSurfaceTractions<float>(const parallel::Exec&, Index, const SurfaceTractionInputs<float>&,
                                          parallel::Span<const Vec3d>, const sph::PeriodicBox<float>&,
                                          parallel::SumByKey&, parallel::Span<BodyLoadSums>);
template Index sumSurfaceTractions<double>(const parallel::Exec&, Index, const SurfaceTractionInputs<double>&,
                                           parallel::Span<const Vec3d>, const sph::PeriodicBox<double>&,
                                           parallel::SumByKey&, parallel::Span<BodyLoadSums>);

}  // namespace gcsph::solids
