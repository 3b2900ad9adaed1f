#include "geometry/PolyhedronMassProperties.hpp"

#include <Eigen/Geometry>

namespace gcsph::geometry {

MassProperties polyhedronMassProperties(const std::vector<Eigen::Vector3d>& vertices,
                                        const std::vector<std::vector<int>>& faces)
{
  Eigen::Vector3d r0 = Eigen::Vector3d::Zero();
  for (const auto& v : vertices) r0 += v;
  r0 /= static_cast<double>(vertices.size());

  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // int (x - r0) dV
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // int (x - r0)(x - r0)^T dV
  for (const auto& f : faces) {
    const Eigen::Vector3d a = vertices[f[0]] - r0;
    for (std::size_t i = 1; i + 1 < f.size(); ++i) {
      const Eigen::Vector3d b = vertices[f[i]] - r0;
      const Eigen::Vector3d c = vertices[f[i + 1]] - r0;
      const double d = a.dot(b.cross(c));
      const Eigen::Vector3d s = a + b + c;
      volume += d / 6.0;
      first += d / 24.0 * s;
      second += d / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
  }
  MassProperties m;
  m.volume = volume;
  const Eigen::Vector3d g = volume != 0.0 ? Eigen::Vector3d(first / volume) : Eigen::Vector3d::Zero();
  m.centre = r0 + g;
  const Eigen::Matrix3d central = second - volume * g * g.transpose();
  m.inertia = central.trace() * Eigen::Matrix3d::Identity() - central;
  return m;
}

}  // namespace gcsph::geometry
