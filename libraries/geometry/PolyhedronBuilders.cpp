#include "geometry/PolyhedronBuilders.hpp"

#include "core/Error.hpp"
#include "geometry/OrthonormalBasis.hpp"
#include "geometry/Shape.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace gcsph::geometry {

namespace {

void requirePositive(double value, const char* what, const char* builder)
{
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream os;
    os.precision(10);
    os << builder << ": " << what << " = " << value << " must be positive and finite";
    throw core::Error(os.str());
  }
}

// The prism over a convex polygon (counter-clockwise around +z, in the plane z = 0),
// from z = -length/2 to +length/2: bottom cap, top cap, then the sides.
ConvexPolyhedron extrude(const std::vector<Eigen::Vector2d>& base, double length, const Eigen::Isometry3d& pose,
                         std::string name)
{
  const int n = static_cast<int>(base.size());
  std::vector<Eigen::Vector3d> v;
  for (const auto& b : base) v.push_back(pose * Eigen::Vector3d(b.x(), b.y(), -0.5 * length));
  for (const auto& b : base) v.push_back(pose * Eigen::Vector3d(b.x(), b.y(), 0.5 * length));
  std::vector<std::vector<int>> faces;
  std::vector<int> bottom, top;
  for (int i = 0; i < n; ++i) {
    bottom.push_back(n - 1 - i);  // seen from -z: reversed
    top.push_back(n + i);
  }
  faces.push_back(bottom);
  faces.push_back(top);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    faces.push_back({i, j, n + j, n + i});
  }
  return ConvexPolyhedron(std::move(v), std::move(faces), std::move(name));
}

}  // namespace

ConvexPolyhedron regularPrism(int sides, double radius, double length, const Eigen::Isometry3d& pose)
{
  if (sides < 3)
    throw core::Error("regularPrism: a regular polygon needs at least 3 sides (got " + std::to_string(sides) + ")");
  requirePositive(radius, "radius", "regularPrism");
  requirePositive(length, "length", "regularPrism");
  std::vector<Eigen::Vector2d> base;
  for (int i = 0; i < sides; ++i) {
    const double phi = 2.0 * std::numbers::pi * i / sides;
    base.emplace_back(radius * std::cos(phi), radius * std::sin(phi));
  }
  return extrude(base, length, pose, std::to_string(sides) + "-gon prism");
}

ConvexPolyhedron regularPrism(int sides, double radius, double length, const Eigen::Vector3d& centre,
                              const Eigen::Vector3d& axis)
{
  const Eigen::Vector3d d = unitDirection(axis, "regularPrism axis");
  const auto [e1, e2] = orthonormalBasis(d);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = e1;
  pose.linear().col(1) = e2;
  pose.linear().col(2) = d;
  pose.translation() = centre;
  return regularPrism(sides, radius, length, pose);
}

ConvexPolyhedron cuboid(const Eigen::Vector3d& lengths, const Eigen::Isometry3d& pose, std::string name)
{
  requirePositive(lengths.x(), "x length", "cuboid");
  requirePositive(lengths.y(), "y length", "cuboid");
  requirePositive(lengths.z(), "z length", "cuboid");
  const double hx = 0.5 * lengths.x();
  const double hy = 0.5 * lengths.y();
  return extrude({{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}, lengths.z(), pose, std::move(name));
}

ConvexPolyhedron trapezoidalPrism(double bottomWidth, double topWidth, double height, double length,
                                  const Eigen::Isometry3d& pose, std::string name)
{
  const char* b = "trapezoidalPrism";
  if (!(bottomWidth >= 0.0 && topWidth >= 0.0 && bottomWidth + topWidth > 0.0) || !std::isfinite(bottomWidth) ||
      !std::isfinite(topWidth)) {
    std::ostringstream os;
    os << b << ": the widths " << bottomWidth << " and " << topWidth << " must be >= 0, finite and not both 0";
    throw core::Error(os.str());
  }
  requirePositive(height, "height", b);
  requirePositive(length, "length", b);
  const double hb = 0.5 * bottomWidth;
  const double ht = 0.5 * topWidth;
  std::vector<Eigen::Vector2d> base{{-hb, 0.0}, {hb, 0.0}};
  if (ht > 0.0) base.emplace_back(ht, height);
  base.emplace_back(-ht, height);
  if (hb == 0.0) base.erase(base.begin());
  return extrude(base, length, pose, std::move(name));
}

}  // namespace gcsph::geometry
