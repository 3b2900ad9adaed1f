#pragma once
// Planar motion of a free body (constant/solidsDict `planarMotion (nx ny nz);`): the body
// moves in the plane normal to n and turns about n only, the 2-D motion of a body spanning a
// slab between symmetry planes (the paper's settling cylinder and drafting-kissing-tumbling
// prisms). The constraint's reactions take the loads' components out of the plane: with
// w = omega n,
//   m a = F - n (n . F),
//   (n . I_w n) d omega/dt = n . M,   I_w = R I R^T (the world-frame inertia),
// exact for any inertia (the gyroscopic term n . (w x I_w w) vanishes for w along n). Why:
// with the ends of such a body on the symmetry planes nothing may move it along n or tilt it,
// but its explicit coupling (25) feeds round-off back into the tilt, which grew from 2e-9 to
// 5e-3 in the dkt tutorial's first 0.03 s on the GPU (float) and ended the run (its README).
// A zero n is no constraint.
#include <Eigen/Core>

namespace gcsph::solids {

inline bool isPlanar(const Eigen::Vector3d& n) { return n.squaredNorm() > 0.0; }

// A linear velocity or acceleration in the plane (unchanged without a constraint).
inline Eigen::Vector3d inPlane(const Eigen::Vector3d& n, const Eigen::Vector3d& v)
{
  return isPlanar(n) ? Eigen::Vector3d(v - n * n.dot(v)) : v;
}

// d w / dt (world frame) of a planar body under the moment M (world frame): n (n . M) / (n . I_w n),
// with r the orientation's rotation matrix and inertia the body-frame tensor.
inline Eigen::Vector3d planarAngularAcceleration(const Eigen::Vector3d& n, const Eigen::Matrix3d& r,
                                                 const Eigen::Matrix3d& inertia, const Eigen::Vector3d& moment)
{
  const Eigen::Vector3d nb = r.transpose() * n;
  return n * (n.dot(moment) / nb.dot(inertia * nb));
}

} // namespace gcsph::solids
