#include "geometry/PolygonClipping.hpp"

#include "geometry/OrthonormalBasis.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>

namespace gcsph::geometry {

namespace {

double perimeter(const Polygon& p)
{
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) s += (p[(i + 1) % p.size()] - p[i]).norm();
  return s;
}

// Drops repeated consecutive vertices (within tol) that clipping leaves where a vertex
// lies on the cutting line.
Polygon withoutRepeats(const Polygon& p, double tol)
{
  Polygon r;
  for (const auto& v : p)
    if (r.empty() || (v - r.back()).norm() > tol) r.push_back(v);
  while (r.size() > 1 && (r.front() - r.back()).norm() <= tol) r.pop_back();
  return r;
}

bool isSliver(const Polygon& p, const Eigen::Vector3d& normal, double tol)
{
  if (p.size() < 3) return true;
  return areaCentroid(p, normal).area <= tol * perimeter(p);
}

}  // namespace

Polygon clipPolygon(const Polygon& p, const Eigen::Vector3d& m, double c)
{
  Polygon out;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = p[i];
    const Eigen::Vector3d& b = p[(i + 1) % n];
    const double sa = m.dot(a) - c;
    const double sb = m.dot(b) - c;
    if (sa <= 0.0) out.push_back(a);
    if ((sa < 0.0 && sb > 0.0) || (sa > 0.0 && sb < 0.0)) out.push_back(a + (sa / (sa - sb)) * (b - a));
  }
  return out;
}

std::vector<Polygon> subtractConvex(const Polygon& p, const Polygon& q, const Eigen::Vector3d& normal, double tol)
{
  std::vector<Polygon> pieces;
  Polygon rest = p;
  const std::size_t n = q.size();
  for (std::size_t k = 0; k < n && rest.size() >= 3; ++k) {
    // normal x edge points into q (q turns counter-clockwise around normal).
    const Eigen::Vector3d in = normal.cross(q[(k + 1) % n] - q[k]);
    const double c = in.dot(q[k]);
    Polygon outside = withoutRepeats(clipPolygon(rest, in, c), tol);
    if (!isSliver(outside, normal, tol)) pieces.push_back(std::move(outside));
    rest = withoutRepeats(clipPolygon(rest, -in, -c), tol);
    if (isSliver(rest, normal, tol)) rest.clear();
  }
  return pieces;
}

Polygon projectedConvexHull(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& normal)
{
  const auto [e1, e2] = orthonormalBasis(normal);
  std::vector<std::array<double, 2>> q;
  q.reserve(points.size());
  for (const auto& x : points) q.push_back({x.dot(e1), x.dot(e2)});
  std::sort(q.begin(), q.end());
  q.erase(std::unique(q.begin(), q.end()), q.end());
  if (q.size() < 3) return {};
  auto turn = [](const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(2 * q.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], q[i]) <= 0.0) --k;
    h[k++] = q[i];
  }
  for (std::size_t i = q.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(h[k - 2], h[k - 1], q[i]) <= 0.0) --k;
    h[k++] = q[i];
  }
  Polygon hull;
  for (std::size_t i = 0; i + 1 < k; ++i) hull.push_back(h[i][0] * e1 + h[i][1] * e2);
  return hull;
}

double unionArea(const std::vector<Polygon>& polygons, const Eigen::Vector3d& normal, double tol)
{
  double total = 0.0;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    std::vector<Polygon> pieces{polygons[i]};
    for (std::size_t j = 0; j < i && !pieces.empty(); ++j) {
      std::vector<Polygon> next;
      for (const Polygon& piece : pieces)
        for (Polygon& r : subtractConvex(piece, polygons[j], normal, tol)) next.push_back(std::move(r));
      pieces = std::move(next);
    }
    for (const Polygon& piece : pieces) total += areaCentroid(piece, normal).area;
  }
  return total;
}

}  // namespace gcsph::geometry
