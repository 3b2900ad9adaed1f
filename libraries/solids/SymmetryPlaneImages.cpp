#include "solids/SymmetryPlaneImages.hpp"

#include <cmath>

namespace gcsph::solids {

bool keepsMirrorImage(const RigidBody& body, int axis)
{
  if (body.motion == BodyMotion::fixed)
    return true;
  if (body.motion != BodyMotion::free || body.planeNormal.squaredNorm() == 0.0)
    return false;
  return std::abs(std::abs(body.planeNormal[axis]) - 1.0) <= 1e-9; // the plane's normal, either sign
}

geometry::SurfaceSamples symmetryPlaneImages(const PlacedBody& placed, const RigidBody& body,
                                             const SymmetryPlaneSampling& sampling, const geometry::BoxDomain& domain,
                                             double reach)
{
  geometry::SurfaceSamples images;
  const Eigen::Matrix3d rotation = placed.shapeToWorld().linear();
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2;
    if (!(sampling.droppedArea[std::size_t(f)] > 0.0) || !keepsMirrorImage(body, axis))
      continue;
    const double plane = f % 2 == 1 ? domain.max[axis] : domain.min[axis];
    const geometry::SurfaceSamples& kept = sampling.kept;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      Eigen::Vector3d x = placed.toWorld(Eigen::Vector3d(kept.position[i].x, kept.position[i].y, kept.position[i].z));
      if (!(std::abs(x[axis] - plane) < reach))
        continue;
      Eigen::Vector3d n = rotation * Eigen::Vector3d(kept.normal[i].x, kept.normal[i].y, kept.normal[i].z);
      x[axis] = 2.0 * plane - x[axis];
      n[axis] = -n[axis];
      images.add(placed.toShape(x), rotation.transpose() * n, 0.0);
    }
  }
  return images;
}

} // namespace gcsph::solids
