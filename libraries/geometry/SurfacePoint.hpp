#pragma once
// The answer of a closest-surface-point query (Shape::closestSurfacePoint).
#include <Eigen/Core>

namespace gcsph::geometry {

struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // the nearest point of the surface
  // Unit outward normal: the gradient of the signed distance at the query point, i.e.
  // +-(x - point)/|x - point| (out of the solid), and the face normal where x lies on the
  // surface. At an edge or corner it is the direction from the surface to x.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double signedDistance = 0.0;  // |x - point|, negative inside the solid
};

}  // namespace gcsph::geometry
