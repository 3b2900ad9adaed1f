#pragma once
// The non-convex bodies of the paper's section 4.2 (Table 3) as compounds of convex parts.
// Dimensions must be positive (core::Error naming the builder otherwise).
#include "geometry/CompoundShape.hpp"

#include <Eigen/Geometry>

namespace gcsph::geometry {

// An annulus approximated by `segments` trapezoidal prisms (the paper: 12), axis z,
// centred at the origin, from z = -height/2 to +height/2: segment k spans the angles
// [k, k+1] 2 pi/segments with its corners on the circles of innerRadius and outerRadius
// (the inner and outer walls are the regular polygons inscribed in those circles).
// Neighbouring segments share their radial faces, which get no particles.
// Paper: innerRadius 0.725e-3, outerRadius 1.45e-3, height 1.75e-3 m.
CompoundShape ring(double innerRadius, double outerRadius, double height, int segments = 12,
                   const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());

// A plus sign extruded: five cuboids of width (x) x height (y) x base (z) each, one at
// the centre and one against each of its four long sides (x = +-width, y = +-height), so
// that the cross is 3 width by 3 height in the xy-plane and base deep along z.
// Our reading of the paper's Table 3 (height h = 1.0e-3, base b = 2.25e-3, width
// w = 0.75e-3 m): the only arrangement of five such disjoint cuboids we found with the
// volume 5 b w h = 8.44e-9 m^3 and the shadow 3 w x b = 5.06e-6 m^2 of Table 4 (both
// 1.031 times the sphere's) is this one, seen along y.
CompoundShape cross(double base, double width, double height,
                    const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());

}  // namespace gcsph::geometry
