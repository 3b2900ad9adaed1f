#include "solids/HydrodynamicLoads.hpp"

#include "core/Error.hpp"

#include <string>

namespace gcsph::solids {

namespace {
Eigen::Vector3d eigen(const Vec3d& v)
{
  return Eigen::Vector3d(v.x, v.y, v.z);
}
}  // namespace

template <class Real>
HydrodynamicLoads<Real>::HydrodynamicLoads(parallel::Backend space) : sum_(space), centres_(space), sums_(space)
{
}

template <class Real>
std::vector<BodyLoads> HydrodynamicLoads<Real>::operator()(const parallel::Exec& exec, Index n,
                                                           const SurfaceTractionInputs<Real>& in,
                                                           const std::vector<RigidBody>& bodies,
                                                           const sph::PeriodicBox<Real>& box)
{
  centresHost_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Eigen::Vector3d& x = bodies[b].state.position;
    centresHost_[b] = Vec3d{x.x(), x.y(), x.z()};
  }
  centres_.copyFromHost(centresHost_);
  sums_.resize(static_cast<Index>(bodies.size()) + 1);
  const Index invalid = sumSurfaceTractions<Real>(exec, n, in, centres_.cview(), box, sum_, sums_.view());
  if (invalid > 0)
    throw core::Error(std::to_string(invalid) + " solidSurface particle(s) have a bodyId that is none of the " +
                      std::to_string(bodies.size()) + " bodies: their loads belong to no body (checkBodyIds names the first)");
  sums_.copyToHost(sumsHost_);
  std::vector<BodyLoads> loads(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    loads[b].pressureForce = eigen(sumsHost_[b].pressureForce);
    loads[b].viscousForce = eigen(sumsHost_[b].viscousForce);
    loads[b].pressureMoment = eigen(sumsHost_[b].pressureMoment);
    loads[b].viscousMoment = eigen(sumsHost_[b].viscousMoment);
  }
  return loads;
}

template class HydrodynamicLoads<float>;
template class HydrodynamicLoads<double>;

}  // namespace gcsph::solids
