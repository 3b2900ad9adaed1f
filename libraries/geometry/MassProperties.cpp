#include "geometry/MassProperties.hpp"

#include "core/Error.hpp"

namespace gcsph::geometry {

MassProperties combine(const std::vector<MassProperties>& parts)
{
  MassProperties total;
  for (const MassProperties& p : parts) {
    total.volume += p.volume;
    total.centre += p.volume * p.centre;
  }
  if (!(total.volume > 0.0)) throw core::Error("mass properties: the parts have no volume to combine");
  total.centre /= total.volume;
  for (const MassProperties& p : parts) {
    const Eigen::Vector3d d = p.centre - total.centre;
    total.inertia += p.inertia + p.volume * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return total;
}

}  // namespace gcsph::geometry
