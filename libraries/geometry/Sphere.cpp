#include "geometry/Sphere.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace gcsph::geometry {

Sphere::Sphere(const Eigen::Vector3d& centre, double radius) : centre_(centre), radius_(radius)
{
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    std::ostringstream os;
    os.precision(10);
    os << "sphere: the radius " << radius << " must be positive and finite";
    throw core::Error(os.str());
  }
  if (!centre.allFinite()) throw core::Error("sphere: the centre is not finite");
}

std::string Sphere::describe() const
{
  std::ostringstream os;
  os << "sphere (radius " << radius_ << ")";
  return os.str();
}

bool Sphere::inside(const Eigen::Vector3d& x) const
{
  return (x - centre_).squaredNorm() <= radius_ * radius_;
}

double Sphere::signedDistance(const Eigen::Vector3d& x) const
{
  return (x - centre_).norm() - radius_;
}

SurfacePoint Sphere::closestSurfacePoint(const Eigen::Vector3d& x) const
{
  const Eigen::Vector3d r = x - centre_;
  const double d = r.norm();
  SurfacePoint s;
  // At the centre every surface point is nearest: take the pole +z.
  s.normal = d > 0.0 ? Eigen::Vector3d(r / d) : Eigen::Vector3d::UnitZ();
  s.point = centre_ + radius_ * s.normal;
  s.signedDistance = d - radius_;
  return s;
}

MassProperties Sphere::massProperties() const
{
  MassProperties m;
  m.volume = 4.0 / 3.0 * std::numbers::pi * radius_ * radius_ * radius_;
  m.centre = centre_;
  m.inertia = 0.4 * m.volume * radius_ * radius_ * Eigen::Matrix3d::Identity();
  return m;
}

double Sphere::projectedArea(const Eigen::Vector3d& direction) const
{
  unitDirection(direction, describe() + ", projected area");
  return std::numbers::pi * radius_ * radius_;
}

Aabb Sphere::boundingBox() const
{
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius_);
  return Aabb{centre_ - r, centre_ + r};
}

double Sphere::surfaceArea() const
{
  return 4.0 * std::numbers::pi * radius_ * radius_;
}

SurfaceSamples Sphere::sampleSurface(double delta0) const
{
  checkSamplingSpacing(delta0, surfaceArea(), describe());
  const double pi = std::numbers::pi;
  const int bands = std::max(1, static_cast<int>(std::lround(pi * radius_ / delta0)));
  SurfaceSamples out;
  for (int k = 0; k < bands; ++k) {
    const double lo = pi * k / bands;
    const double hi = pi * (k + 1) / bands;
    const double theta = 0.5 * (lo + hi);
    const int m = std::max(1, static_cast<int>(std::lround(2.0 * pi * radius_ * std::sin(theta) / delta0)));
    const double area = 2.0 * pi * radius_ * radius_ * (std::cos(lo) - std::cos(hi)) / m;
    const double offset = (k % 2 == 1) ? 0.5 : 0.0;
    for (int j = 0; j < m; ++j) {
      const double phi = 2.0 * pi * (j + offset) / m;
      const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      out.add(centre_ + radius_ * n, n, area);
    }
  }
  return out;
}

}  // namespace gcsph::geometry
