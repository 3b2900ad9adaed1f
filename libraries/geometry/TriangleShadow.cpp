#include "geometry/TriangleShadow.hpp"

#include "geometry/OrthonormalBasis.hpp"
#include "geometry/PolygonClipping.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace gcsph::geometry {

double triangleShadowArea(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles,
                          const Eigen::Vector3d& d, double tol)
{
  const auto [e1, e2] = orthonormalBasis(d);
  // The front-facing triangles, projected onto the plane through the origin normal to d
  // (counter-clockwise around d, since they face it), with their bounding rectangles.
  std::vector<Polygon> shadows;
  std::vector<Eigen::Vector4d> rect;  // (min u, min v, max u, max v)
  for (const auto& t : triangles) {
    const Eigen::Vector3d& a = vertices[t[0]];
    const Eigen::Vector3d& b = vertices[t[1]];
    const Eigen::Vector3d& c = vertices[t[2]];
    if (!((b - a).cross(c - a).dot(d) > 0.0)) continue;
    Polygon p;
    Eigen::Vector4d r(1e300, 1e300, -1e300, -1e300);
    for (const Eigen::Vector3d* x : {&a, &b, &c}) {
      const double u = x->dot(e1), v = x->dot(e2);
      p.push_back(u * e1 + v * e2);
      r = Eigen::Vector4d(std::min(r[0], u), std::min(r[1], v), std::max(r[2], u), std::max(r[3], v));
    }
    shadows.push_back(std::move(p));
    rect.push_back(r);
  }
  if (shadows.empty()) return 0.0;

  // A uniform grid of about one cell per triangle over the shadow's bounding rectangle.
  Eigen::Vector4d all = rect[0];
  for (const auto& r : rect) all = Eigen::Vector4d(std::min(all[0], r[0]), std::min(all[1], r[1]),
                                                    std::max(all[2], r[2]), std::max(all[3], r[3]));
  const int n = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(shadows.size()))), 1, 512);
  const double du = std::max(all[2] - all[0], tol) / n, dv = std::max(all[3] - all[1], tol) / n;
  auto cellRange = [&](const Eigen::Vector4d& r) {
    auto clampCell = [&](double x) { return std::clamp(static_cast<int>(std::floor(x)), 0, n - 1); };
    return std::array<int, 4>{clampCell((r[0] - tol - all[0]) / du), clampCell((r[1] - tol - all[1]) / dv),
                              clampCell((r[2] + tol - all[0]) / du), clampCell((r[3] + tol - all[1]) / dv)};
  };
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(n) * n);
  std::vector<int> seen(shadows.size(), -1);
  double total = 0.0;
  for (std::size_t i = 0; i < shadows.size(); ++i) {
    const auto c = cellRange(rect[i]);
    std::vector<int> earlier;
    for (int iu = c[0]; iu <= c[2]; ++iu)
      for (int iv = c[1]; iv <= c[3]; ++iv)
        for (int j : grid[static_cast<std::size_t>(iu) * n + iv]) {
          if (seen[j] == static_cast<int>(i)) continue;
          seen[j] = static_cast<int>(i);
          const Eigen::Vector4d& r = rect[j];
          if (r[0] <= rect[i][2] + tol && rect[i][0] <= r[2] + tol && r[1] <= rect[i][3] + tol &&
              rect[i][1] <= r[3] + tol)
            earlier.push_back(j);
        }
    std::sort(earlier.begin(), earlier.end());
    std::vector<Polygon> pieces{shadows[i]};
    for (int j : earlier) {
      std::vector<Polygon> next;
      for (const Polygon& piece : pieces)
        for (Polygon& r : subtractConvex(piece, shadows[j], d, tol)) next.push_back(std::move(r));
      pieces = std::move(next);
      if (pieces.empty()) break;
    }
    for (const Polygon& piece : pieces) total += areaCentroid(piece, d).area;
    for (int iu = c[0]; iu <= c[2]; ++iu)
      for (int iv = c[1]; iv <= c[3]; ++iv) grid[static_cast<std::size_t>(iu) * n + iv].push_back(static_cast<int>(i));
  }
  return total;
}

}  // namespace gcsph::geometry
