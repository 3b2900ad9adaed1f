#pragma once
// Checks shared by the shape tests: the sampled particles lie on the surface, their
// normals are unit and point out of the solid (a step along n leaves it, a step against n
// enters it), and their spacing is near delta0.
#include "core/Error.hpp"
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

}  // namespace gcsph::geometry::test
