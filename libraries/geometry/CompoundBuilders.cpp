#include "geometry/CompoundBuilders.hpp"

#include "core/Error.hpp"
#include "geometry/PolyhedronBuilders.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace gcsph::geometry {

namespace {

void requirePositive(double value, const char* what, const char* builder, const char* hint = "")
{
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream os;
    os.precision(10);
    os << builder << ": " << what << " = " << value << " must be positive and finite" << hint;
    throw core::Error(os.str());
  }
}

}  // namespace

CompoundShape ring(double innerRadius, double outerRadius, double height, int segments, const Eigen::Isometry3d& pose)
{
  requirePositive(innerRadius, "innerRadius", "ring", " (for a solid disc use regularPrism)");
  requirePositive(outerRadius, "outerRadius", "ring");
  requirePositive(height, "height", "ring");
  if (!(outerRadius > innerRadius)) {
    std::ostringstream os;
    os << "ring: outerRadius " << outerRadius << " must exceed innerRadius " << innerRadius;
    throw core::Error(os.str());
  }
  if (segments < 3) throw core::Error("ring: needs at least 3 segments (got " + std::to_string(segments) + ")");
  const double half = std::numbers::pi / segments;  // half the angle of a segment
  std::vector<ConvexPolyhedron> parts;
  for (int k = 0; k < segments; ++k) {
    // Local y of the trapezoidal prism along the segment's bisector, its inner side on the
    // inner polygon's edge.
    const double bisector = (2 * k + 1) * half;
    const Eigen::Isometry3d local = pose *
                                    Eigen::AngleAxisd(bisector - 0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()) *
                                    Eigen::Translation3d(0.0, innerRadius * std::cos(half), 0.0);
    parts.push_back(trapezoidalPrism(2 * innerRadius * std::sin(half), 2 * outerRadius * std::sin(half),
                                     (outerRadius - innerRadius) * std::cos(half), height, local,
                                     "segment " + std::to_string(k)));
  }
  return CompoundShape(std::move(parts), "ring");
}

CompoundShape cross(double base, double width, double height, const Eigen::Isometry3d& pose)
{
  requirePositive(base, "base", "cross");
  requirePositive(width, "width", "cross");
  requirePositive(height, "height", "cross");
  const Eigen::Vector3d size(width, height, base);
  const Eigen::Vector3d offsets[5] = {{0, 0, 0}, {width, 0, 0}, {-width, 0, 0}, {0, height, 0}, {0, -height, 0}};
  const char* names[5] = {"centre", "+x arm", "-x arm", "+y arm", "-y arm"};
  std::vector<ConvexPolyhedron> parts;
  for (int k = 0; k < 5; ++k) parts.push_back(cuboid(size, pose * Eigen::Translation3d(offsets[k]), names[k]));
  return CompoundShape(std::move(parts), "cross");
}

}  // namespace gcsph::geometry
