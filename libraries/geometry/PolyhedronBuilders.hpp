#pragma once
// Builders of the convex polyhedra of the paper's cases (section 4.2, Table 3): the
// regular n-gon prism that stands in for a cylinder, the cuboid (the cross's parts), the
// trapezoidal prism (the ring's parts). Each builds in its own frame and then applies
// `pose` (a rigid motion) and names the result (for messages); invalid dimensions throw core::Error naming the builder.
#include "geometry/ConvexPolyhedron.hpp"

#include <Eigen/Geometry>
#include <string>

namespace gcsph::geometry {

// Right prism over the regular polygon of `sides` vertices on the circle of `radius`
// (circumradius) in the xy-plane, the first vertex on +x, from z = -length/2 to
// +length/2. sides >= 3, radius > 0, length > 0.
ConvexPolyhedron regularPrism(int sides, double radius, double length,
                              const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
// The same with the axis along `axis` (any non-zero vector) through `centre`; the first
// vertex lies along the e1 of orthonormalBasis(axis) (OrthonormalBasis.hpp).
ConvexPolyhedron regularPrism(int sides, double radius, double length, const Eigen::Vector3d& centre,
                              const Eigen::Vector3d& axis);

// Box of the given edge lengths (all > 0) centred at the origin, edges along x, y, z.
ConvexPolyhedron cuboid(const Eigen::Vector3d& lengths, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                        std::string name = "cuboid");

// Prism over the isosceles trapezoid with the side of `bottomWidth` on y = 0 and that of
// `topWidth` on y = `height`, both centred on x = 0, from z = -length/2 to +length/2.
// Widths >= 0, not both 0 (one zero gives a triangular prism); height, length > 0.
ConvexPolyhedron trapezoidalPrism(double bottomWidth, double topWidth, double height, double length,
                                  const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                                  std::string name = "trapezoidal prism");

}  // namespace gcsph::geometry
