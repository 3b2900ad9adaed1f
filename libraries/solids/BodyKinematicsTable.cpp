#include "solids/BodyKinematicsTable.hpp"

#include <stdexcept>
#include <string>

namespace gcsph::solids {

namespace {
template <class Real> Vec3<Real> vec(const Eigen::Vector3d& v)
{
  return Vec3<Real>{static_cast<Real>(v.x()), static_cast<Real>(v.y()), static_cast<Real>(v.z())};
}
}  // namespace

template <class Real> BodyKinematics<Real> toBodyKinematics(const RigidBodyState& state, const BodyAcceleration& a)
{
  const Eigen::Matrix3d r = state.orientation.normalized().toRotationMatrix();
  BodyKinematics<Real> k;
  k.position = vec<Real>(state.position);
  k.r0 = vec<Real>(r.row(0).transpose());
  k.r1 = vec<Real>(r.row(1).transpose());
  k.r2 = vec<Real>(r.row(2).transpose());
  k.velocity = vec<Real>(state.velocity);
  k.angularVelocity = vec<Real>(state.angularVelocity);
  k.acceleration = vec<Real>(a.linear);
  k.angularAcceleration = vec<Real>(a.angular);
  return k;
}

template <class Real> void BodyKinematicsTable<Real>::upload(const std::vector<BodyStage>& stages)
{
  host_.resize(stages.size());
  for (std::size_t b = 0; b < stages.size(); ++b)
    host_[b] = toBodyKinematics<Real>(stages[b].state, stages[b].acceleration);
  push();
}

template <class Real>
void BodyKinematicsTable<Real>::upload(const std::vector<RigidBody>& bodies,
                                       const std::vector<BodyAcceleration>& accelerations)
{
  if (accelerations.size() != bodies.size())
    throw std::invalid_argument("BodyKinematicsTable::upload: " + std::to_string(accelerations.size()) +
                                " accelerations for " + std::to_string(bodies.size()) + " bodies");
  host_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b)
    host_[b] = toBodyKinematics<Real>(bodies[b].state, accelerations[b]);
  push();
}

template <class Real> void BodyKinematicsTable<Real>::push()
{
  device_.copyFromHost(host_);
}

template class BodyKinematicsTable<float>;
template class BodyKinematicsTable<double>;
template BodyKinematics<float> toBodyKinematics<float>(const RigidBodyState&, const BodyAcceleration&);
template BodyKinematics<double> toBodyKinematics<double>(const RigidBodyState&, const BodyAcceleration&);

}  // namespace gcsph::solids
