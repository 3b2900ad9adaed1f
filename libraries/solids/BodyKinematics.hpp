#pragma once
// BodyKinematics<Real>: what a particle kernel needs of one rigid body at one stage, as a
// plain aggregate of Vec3 (no Eigen: it is read on the device). World frame; the rotation
// R (body -> world, from the orientation quaternion) by rows, so R X = (r0.X, r1.X, r2.X).
// Filled on the host from the bodies' stage states by BodyKinematicsTable.
#include "parallel/Macros.hpp"
#include "parallel/Vec3.hpp"

namespace gcsph::solids {

template <class Real> struct BodyKinematics {
  Vec3<Real> position{};             // x_b, centre of mass
  Vec3<Real> r0{}, r1{}, r2{};       // rows of R
  Vec3<Real> velocity{};             // v_b
  Vec3<Real> angularVelocity{};      // w_b
  Vec3<Real> acceleration{};         // a_b
  Vec3<Real> angularAcceleration{};  // alpha_b

  // R X: a body-frame vector in the world frame.
  GCSPH_HD constexpr Vec3<Real> rotate(const Vec3<Real>& x) const
  {
    return Vec3<Real>{dot(r0, x), dot(r1, x), dot(r2, x)};
  }
};

}  // namespace gcsph::solids
