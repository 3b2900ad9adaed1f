#pragma once
// Two unit vectors e1, e2 completing a unit direction d to a right-handed frame
// (e1 x e2 = d). Deterministic: e1 is the unit x axis made orthogonal to d, or the unit y
// axis where d is within about 35 degrees of x, so builders give repeatable vertices.
#include <Eigen/Geometry>
#include <cmath>
#include <utility>

namespace gcsph::geometry {

inline std::pair<Eigen::Vector3d, Eigen::Vector3d> orthonormalBasis(const Eigen::Vector3d& d)
{
  const Eigen::Vector3d seed = std::abs(d.x()) < 0.8 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = (seed - seed.dot(d) * d).normalized();
  return {e1, d.cross(e1)};
}

}  // namespace gcsph::geometry
