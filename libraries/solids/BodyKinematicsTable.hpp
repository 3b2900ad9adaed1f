#pragma once
// BodyKinematicsTable<Real>: the bodies' stage states and accelerations as a device array
// of BodyKinematics (one entry per body, in the order of the case's bodies: bodyId), for
// SolidSurfaceKinematics. Filled from the host once per stage; after the first upload for a
// given body count nothing is allocated (a host staging vector and a device array, both
// kept).
#include "parallel/Backend.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/Index.hpp"
#include "parallel/Span.hpp"
#include "solids/BodyKinematics.hpp"
#include "solids/RigidBody.hpp"
#include "solids/RigidBodyMotion.hpp"

#include <vector>

namespace gcsph::solids {

template <class Real> class BodyKinematicsTable {
public:
  explicit BodyKinematicsTable(parallel::Backend space) : device_(space) {}

  // The stages of predictBody / correctBody (state and acceleration), body by body.
  void upload(const std::vector<BodyStage>& stages);
  // Each body's own state with the given accelerations (as many as bodies; throws
  // std::invalid_argument otherwise), e.g. the initial state of a run.
  void upload(const std::vector<RigidBody>& bodies, const std::vector<BodyAcceleration>& accelerations);

  Index size() const { return device_.size(); }
  parallel::Span<const BodyKinematics<Real>> view() const { return device_.cview(); }
  // The last upload, as converted (host copy).
  const std::vector<BodyKinematics<Real>>& host() const { return host_; }

private:
  void push();
  parallel::DeviceArray<BodyKinematics<Real>> device_;
  std::vector<BodyKinematics<Real>> host_;
};

// One body's kinematics in Real: R from the (renormalised) orientation.
template <class Real> BodyKinematics<Real> toBodyKinematics(const RigidBodyState& state, const BodyAcceleration& a);

extern template class BodyKinematicsTable<float>;
extern template class BodyKinematicsTable<double>;
extern template BodyKinematics<float> toBodyKinematics<float>(const RigidBodyState&, const BodyAcceleration&);
extern template BodyKinematics<double> toBodyKinematics<double>(const RigidBodyState&, const BodyAcceleration&);

}  // namespace gcsph::solids
