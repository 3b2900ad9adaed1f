#pragma once
// The analytic sphere (NUMERICS.md 2.6; the paper's reference body of section 4.2).
#include "geometry/Shape.hpp"

namespace gcsph::geometry {

class Sphere final : public Shape {
public:
  // radius > 0 and finite, centre finite; core::Error otherwise.
  Sphere(const Eigen::Vector3d& centre, double radius);

  const Eigen::Vector3d& centre() const { return centre_; }
  double radius() const { return radius_; }

  std::string describe() const override;
  bool inside(const Eigen::Vector3d& x) const override;
  SurfacePoint closestSurfacePoint(const Eigen::Vector3d& x) const override;
  double signedDistance(const Eigen::Vector3d& x) const override;
  // V = 4/3 pi r^3 at the centre, I = 2/5 V r^2 (identity).
  MassProperties massProperties() const override;
  double projectedArea(const Eigen::Vector3d& direction) const override;  // pi r^2
  Aabb boundingBox() const override;
  double surfaceArea() const override;  // 4 pi r^2
  // Latitude rings, the paper's "parameterisation of the surface": n = round(pi r/delta0)
  // bands of equal polar angle, band k holding m_k = round(2 pi r sin(theta_k)/delta0)
  // (at least 1) particles at its mid angle theta_k, equally spaced in azimuth, every other
  // band turned by half a step. A particle carries its band's exact area
  // 2 pi r^2 (cos theta_lo - cos theta_hi) / m_k, so the areas add up to 4 pi r^2.
  SurfaceSamples sampleSurface(double delta0) const override;

private:
  Eigen::Vector3d centre_;
  double radius_;
};

}  // namespace gcsph::geometry
