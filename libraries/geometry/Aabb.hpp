#pragma once
// An axis-aligned bounding box (host geometry, Eigen): the extent of a shape for the
// neighbour grid, the fluid carve-out and the broad phase of the overlap checks.
#include <Eigen/Core>

namespace gcsph::geometry {

struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();

  Eigen::Vector3d extent() const { return max - min; }
  // True where the boxes share a point, each widened by tol on every side.
  bool overlaps(const Aabb& o, double tol = 0.0) const
  {
    return ((min.array() - tol) <= (o.max.array() + tol)).all() && ((o.min.array() - tol) <= (max.array() + tol)).all();
  }
  void extend(const Eigen::Vector3d& x)
  {
    min = min.cwiseMin(x);
    max = max.cwiseMax(x);
  }
  void extend(const Aabb& o)
  {
    min = min.cwiseMin(o.min);
    max = max.cwiseMax(o.max);
  }
};

}  // namespace gcsph::geometry
