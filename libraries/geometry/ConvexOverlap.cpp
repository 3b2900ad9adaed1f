#include "geometry/ConvexOverlap.hpp"

#include <algorithm>
#include <limits>

namespace gcsph::geometry {

namespace {

// Overlap of the projections of both vertex sets on the unit axis.
double overlapAlong(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Eigen::Vector3d& axis)
{
  double aMin = std::numeric_limits<double>::infinity(), aMax = -aMin, bMin = aMin, bMax = -aMin;
  for (const auto& v : a.vertices()) {
    aMin = std::min(aMin, axis.dot(v));
    aMax = std::max(aMax, axis.dot(v));
  }
  for (const auto& v : b.vertices()) {
    bMin = std::min(bMin, axis.dot(v));
    bMax = std::max(bMax, axis.dot(v));
  }
  return std::min(aMax, bMax) - std::max(aMin, bMin);
}

}  // namespace

double convexOverlapDepth(const ConvexPolyhedron& a, const ConvexPolyhedron& b)
{
  double depth = std::numeric_limits<double>::infinity();
  for (int f = 0; f < a.faceCount(); ++f) depth = std::min(depth, overlapAlong(a, b, a.faceNormal(f)));
  for (int f = 0; f < b.faceCount(); ++f) depth = std::min(depth, overlapAlong(a, b, b.faceNormal(f)));
  for (const auto& [i, j] : a.edges()) {
    const Eigen::Vector3d ea = (a.vertices()[j] - a.vertices()[i]).normalized();
    for (const auto& [k, l] : b.edges()) {
      const Eigen::Vector3d c = ea.cross((b.vertices()[l] - b.vertices()[k]).normalized());
      if (c.norm() > 1e-6) depth = std::min(depth, overlapAlong(a, b, c.normalized()));
    }
  }
  return depth;
}

}  // namespace gcsph::geometry
