#pragma once
// Checks shared by the shape tests: the sampled particles lie on the surface, their
// normals are unit and point out of the solid (a step along n leaves it, a step against n
// enters it), and their spacing is near delta0.
#include "RasterShadow.hpp"
#include "core/Error.hpp"
#include "geometry/ConvexPolyhedron.hpp"
#include "geometry/OrthonormalBasis.hpp"
#include "geometry/Shape.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>

namespace gcsph::geometry::test {

inline Eigen::Vector3d toEigen(const Vec3d& v)
{
  return {v.x, v.y, v.z};
}

inline std::string errorOf(const std::function<void()>& f)
{
  try {
    f();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "no error";
}

// Every particle on the surface (|signed distance| <= tol), unit normal, outward.
inline void expectOnSurfaceAndOutward(const Shape& shape, const SurfaceSamples& s, double delta0, double tol)
{
  ASSERT_EQ(s.position.size(), s.normal.size());
  ASSERT_EQ(s.position.size(), s.area.size());
  ASSERT_GT(s.size(), 0u);
  const double step = 0.01 * delta0;
  int bad = 0;
  for (std::size_t i = 0; i < s.size() && bad < 5; ++i) {
    const Eigen::Vector3d x = toEigen(s.position[i]);
    const Eigen::Vector3d n = toEigen(s.normal[i]);
    const bool ok = std::abs(n.norm() - 1.0) < 1e-12 && std::abs(shape.signedDistance(x)) <= tol &&
                    shape.signedDistance(x + step * n) > 0.0 && shape.signedDistance(x - step * n) < 0.0 &&
                    !shape.inside(x + step * n) && shape.inside(x - step * n) && s.area[i] > 0.0;
    if (!ok) {
      ++bad;
      ADD_FAILURE() << shape.describe() << ": particle " << i << " at (" << x.transpose() << ") normal ("
                    << n.transpose() << ") |n| " << n.norm() << " distance " << shape.signedDistance(x) << " out "
                    << shape.signedDistance(x + step * n) << " in " << shape.signedDistance(x - step * n) << " area "
                    << s.area[i];
    }
  }
}

// Nearest-neighbour distance of every particle (brute force).
inline std::vector<double> nearestDistances(const SurfaceSamples& s)
{
  std::vector<double> d(s.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double r = norm(s.position[i] - s.position[j]);
      d[i] = std::min(d[i], r);
      d[j] = std::min(d[j], r);
    }
  return d;
}

// Near-uniform spacing: no two particles closer than lo delta0, none further than
// hi delta0 from its nearest neighbour.
inline void expectSpacing(const SurfaceSamples& s, double delta0, double lo, double hi)
{
  const std::vector<double> d = nearestDistances(s);
  const auto [mn, mx] = std::minmax_element(d.begin(), d.end());
  EXPECT_GE(*mn, lo * delta0) << "particles closer than " << lo << " delta0";
  EXPECT_LE(*mx, hi * delta0) << "a particle further than " << hi << " delta0 from all others";
}

// |signed distance| against the nearest of a dense sampling of the surface: the samples
// lie on the surface, so none is nearer than the true distance, and the nearest is within
// `spacing` of the closest surface point.
inline void expectDistanceAgainstSamples(const Shape& shape, const SurfaceSamples& s, double spacing,
                                         const std::vector<Eigen::Vector3d>& points)
{
  for (const auto& x : points) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& p : s.position) nearest = std::min(nearest, (x - toEigen(p)).norm());
    const double d = std::abs(shape.signedDistance(x));
    EXPECT_LE(d, nearest + 1e-12 * spacing) << shape.describe() << " at " << x.transpose();
    EXPECT_GE(d, nearest - spacing) << shape.describe() << " at " << x.transpose();
  }
}

// Whether the line x = o + t d (any t) meets the convex polyhedron: the interval of t
// inside every face plane is not empty.
inline bool lineMeets(const ConvexPolyhedron& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d)
{
  double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
  for (int f = 0; f < p.faceCount(); ++f) {
    const double nd = p.faceNormal(f).dot(d);
    const double gap = p.faceOffset(f) - p.faceNormal(f).dot(o);
    if (std::abs(nd) < 1e-15) {
      if (gap < 0.0) return false;
    } else if (nd > 0.0) {
      hi = std::min(hi, gap / nd);
    } else {
      lo = std::max(lo, gap / nd);
    }
  }
  return lo <= hi;
}

// The shadow area of a union of convex parts along the unit direction d (RasterShadow.hpp).
inline double rasterShadowArea(const std::vector<ConvexPolyhedron>& parts, const Eigen::Vector3d& d, int n)
{
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : parts) points.insert(points.end(), p.vertices().begin(), p.vertices().end());
  return rasterShadow(points, d, n, [&](const Eigen::Vector3d& o) {
    return std::any_of(parts.begin(), parts.end(), [&](const ConvexPolyhedron& p) { return lineMeets(p, o, d); });
  });
}

}  // namespace gcsph::geometry::test
