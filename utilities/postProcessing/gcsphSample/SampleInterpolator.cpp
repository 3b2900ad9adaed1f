#include "SampleInterpolator.hpp"

#include "parallel/DeviceArray.hpp"
#include "parallel/DeviceMemory.hpp"
#include "sph/CellWalkView.hpp"
#include "sph/CorrectedGradient.hpp"
#include "sph/CorrectionTensors.hpp"
#include "sph/QuadraticInterpolation.hpp"
#include "sph/NeighbourSearch.hpp"
#include "sph/QuinticKernel.hpp"

namespace gcsph::sample {

struct SampleInterpolator::Impl {
  parallel::Exec exec;
  sph::QuinticKernel<double> kernel;
  sph::NeighbourSearch<double> search;
  std::vector<Index> permutation;  // sorted slot k holds input particle permutation[k]
  parallel::DeviceArray<Vec3<double>> positions;  // sorted
  parallel::DeviceArray<double> volumes;          // sorted
  parallel::DeviceArray<sph::SymTensor3<double>> b, bhat;
  parallel::DeviceArray<std::int32_t> flags;
  sph::CorrectionFallbacks fallbacks;
  mutable parallel::Workspace ws;
  mutable std::int64_t lastFirstOrder = 0; // of the last interpolate()

  Impl(const parallel::Exec& e, const sph::PeriodicBox<double>& box, double R)
      : exec(e), kernel(R / sph::QuinticKernel<double>::kappa), search(e, box, R), ws(e.backend)
  {
  }
};

SampleInterpolator::SampleInterpolator(const parallel::Exec& exec, const sph::PeriodicBox<double>& box,
                                       double supportRadius, const std::vector<Point>& positions,
                                       const std::vector<double>& volumes)
    : impl_(std::make_unique<Impl>(exec, box, supportRadius))
{
  Impl& m = *impl_;
  const Index n = static_cast<Index>(positions.size());
  std::vector<Vec3<double>> x(positions.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = Vec3<double>{positions[i][0], positions[i][1], positions[i][2]};
  const parallel::DeviceArray<Vec3<double>> unsorted(exec.backend, x);
  const parallel::Span<const Index> perm = m.search.sort(unsorted.view());
  m.permutation.resize(static_cast<std::size_t>(n));
  parallel::copyBytes(parallel::Backend::cpu, m.permutation.data(), exec.backend, perm.data(),
                      m.permutation.size() * sizeof(Index));
  std::vector<Vec3<double>> xs(x.size());
  std::vector<double> vs(x.size());
  for (std::size_t k = 0; k < xs.size(); ++k) {
    xs[k] = x[static_cast<std::size_t>(m.permutation[k])];
    vs[k] = volumes[static_cast<std::size_t>(m.permutation[k])];
  }
  m.positions = parallel::DeviceArray<Vec3<double>>(exec.backend, xs);
  m.volumes = parallel::DeviceArray<double>(exec.backend, vs);
  m.b = parallel::DeviceArray<sph::SymTensor3<double>>(exec.backend, n);
  m.bhat = parallel::DeviceArray<sph::SymTensor3<double>>(exec.backend, n);
  m.flags = parallel::DeviceArray<std::int32_t>(exec.backend, n);
  const auto walk = m.search.cellWalk(m.positions.view());
  m.fallbacks = sph::computeCorrectionTensors<double>(exec, m.kernel, walk, m.volumes.view(),
                                                      sph::ParticleRange::all(n),
                                                      {m.b.view(), m.bhat.view(), m.flags.view()}, m.ws);
}

SampleInterpolator::~SampleInterpolator() = default;

std::int64_t SampleInterpolator::fallbacks() const
{
  return impl_->fallbacks.b;
}

std::int64_t SampleInterpolator::firstOrderPoints() const
{
  return impl_->lastFirstOrder;
}

std::vector<double> SampleInterpolator::interpolate(const std::vector<double>& values,
                                                    const std::vector<Point>& points) const
{
  Impl& m = *impl_;
  const Index n = static_cast<Index>(m.permutation.size());
  std::vector<double> fs(values.size());
  for (std::size_t k = 0; k < fs.size(); ++k) fs[k] = values[static_cast<std::size_t>(m.permutation[k])];
  std::vector<Vec3<double>> xp(points.size());
  for (std::size_t k = 0; k < xp.size(); ++k) xp[k] = Vec3<double>{points[k][0], points[k][1], points[k][2]};
  const parallel::DeviceArray<double> f(m.exec.backend, fs);
  const parallel::DeviceArray<Vec3<double>> at(m.exec.backend, xp);
  parallel::DeviceArray<Vec3<double>> grad(m.exec.backend, n);
  parallel::DeviceArray<double> out(m.exec.backend, static_cast<Index>(points.size()));
  parallel::DeviceArray<std::int32_t> status(m.exec.backend, static_cast<Index>(points.size()));
  const auto walk = m.search.cellWalk(m.positions.view());
  const sph::OperatorFields<double> fields{m.volumes.view(), m.b.view(), m.bhat.view()};
  // The gradient only serves the first-order fallback of ill-conditioned points.
  sph::correctedGradient<double>(m.exec, m.kernel, walk, fields, f.view(), sph::ParticleRange::all(n), grad.view());
  const sph::QuadraticInterpolationCounts counts = sph::quadraticInterpolation<double>(
      m.exec, m.kernel, walk, m.volumes.view(), f.view(), grad.view(), at.view(), out.view(), status.view(), m.ws);
  m.lastFirstOrder = counts.fellBack;
  parallel::synchronize(m.exec);
  return out.toHost();
}

}  // namespace gcsph::sample
