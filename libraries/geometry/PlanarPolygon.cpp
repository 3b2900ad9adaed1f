#include "geometry/PlanarPolygon.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

namespace gcsph::geometry {

Eigen::Vector3d newellNormal(const Polygon& p)
{
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  const std::size_t m = p.size();
  for (std::size_t i = 0; i < m; ++i) n += p[i].cross(p[(i + 1) % m]);
  return n;
}

AreaCentroid areaCentroid(const Polygon& p, const Eigen::Vector3d& normal)
{
  AreaCentroid r;
  if (p.empty()) return r;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const double a = 0.5 * (p[i] - p[0]).cross(p[i + 1] - p[0]).dot(normal);
    r.area += a;
    moment += a * (p[0] + p[i] + p[i + 1]) / 3.0;
  }
  if (r.area != 0.0) {
    r.centroid = moment / r.area;
  } else {
    for (const auto& v : p) r.centroid += v;
    r.centroid /= static_cast<double>(p.size());
  }
  return r;
}

Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& x)
{
  const Eigen::Vector3d e = b - a;
  const double l2 = e.squaredNorm();
  if (l2 == 0.0) return a;
  const double t = std::clamp((x - a).dot(e) / l2, 0.0, 1.0);
  return a + t * e;
}

Eigen::Vector3d closestPointOnConvexPolygon(const Polygon& p, const Eigen::Vector3d& normal, const Eigen::Vector3d& x)
{
  // Project onto the plane; the projection is the answer if it lies inside every edge
  // (left of each edge seen from the normal side), else the nearest edge point is.
  const Eigen::Vector3d q = x - (x - p[0]).dot(normal) * normal;
  const std::size_t m = p.size();
  bool in = true;
  for (std::size_t i = 0; i < m && in; ++i) {
    const Eigen::Vector3d e = p[(i + 1) % m] - p[i];
    if (normal.cross(e).dot(q - p[i]) < 0.0) in = false;
  }
  if (in) return q;
  Eigen::Vector3d best = p[0];
  double bestD2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector3d c = closestPointOnSegment(p[i], p[(i + 1) % m], x);
    const double d2 = (x - c).squaredNorm();
    if (d2 < bestD2) {
      bestD2 = d2;
      best = c;
    }
  }
  return best;
}

}  // namespace gcsph::geometry
