#pragma once
// Exact mass properties of a solid of unit density (NUMERICS.md 2.6: "computed exactly from
// the geometry, never from the particles"). Multiply volume and inertia by the density.
#include <Eigen/Core>
#include <vector>

namespace gcsph::geometry {

struct MassProperties {
  double volume = 0.0;                                // = mass at unit density
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();   // centre of mass
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre: int (|r|^2 1 - r r^T) dV
};

// The mass properties of a union of disjoint bodies: volumes add, the centre is the
// volume-weighted mean, inertias add after moving each to the common centre (parallel
// axis theorem, I + V (|d|^2 1 - d d^T)). Throws core::Error on no parts or zero volume.
MassProperties combine(const std::vector<MassProperties>& parts);

}  // namespace gcsph::geometry
