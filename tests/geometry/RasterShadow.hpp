#pragma once
// The shadow area of a solid along the unit direction d by casting an n x n grid of lines
// parallel to d across the projected bounding rectangle of `points` (the solid's vertices);
// hits(o) says whether the line through o along d meets the solid. An independent check of
// the shapes' projectedArea, to O(perimeter / n).
#include "geometry/OrthonormalBasis.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <limits>

namespace gcsph::geometry::test {

template <class Points, class Hits>
double rasterShadow(const Points& points, const Eigen::Vector3d& d, int n, Hits hits)
{
  const auto [e1, e2] = orthonormalBasis(d);
  double lo1 = std::numeric_limits<double>::infinity(), hi1 = -lo1, lo2 = lo1, hi2 = -lo1;
  for (const Eigen::Vector3d& v : points) {
    lo1 = std::min(lo1, v.dot(e1)), hi1 = std::max(hi1, v.dot(e1));
    lo2 = std::min(lo2, v.dot(e2)), hi2 = std::max(hi2, v.dot(e2));
  }
  const double h1 = (hi1 - lo1) / n, h2 = (hi2 - lo2) / n;
  long count = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (hits(Eigen::Vector3d((lo1 + (i + 0.5) * h1) * e1 + (lo2 + (j + 0.5) * h2) * e2))) ++count;
  return count * h1 * h2;
}

}  // namespace gcsph::geometry::test
