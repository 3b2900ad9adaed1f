#pragma once
// The area of the shadow of a closed triangle mesh, convex or not (the A_p of the drag
// coefficient (36), NUMERICS.md 2.6).
//
// Every line along d through the shadow enters the solid through a triangle that faces d,
// so the shadow is the union of the projections of the triangles with n.d > 0. For a convex
// mesh they tile it (and 1/2 sum |n.d| A is the area); for a non-convex one they overlap
// where the line enters more than once, so we take the exact union: each projected triangle
// less all earlier ones that can touch it (PolygonClipping's subtractConvex, candidates
// from a uniform grid over the shadow's bounding rectangle). Exact to round-off and to the
// sliver tolerance `tol` of subtractConvex (an error of about tol x perimeter per piece).
// Cost: about linear in the triangle count where few projections overlap; a projection
// covered by k layers is cut by each of them.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace gcsph::geometry {

double triangleShadowArea(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles,
                          const Eigen::Vector3d& unitDirection, double tol);

}  // namespace gcsph::geometry
