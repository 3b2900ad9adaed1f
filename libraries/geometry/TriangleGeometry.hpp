#pragma once
// Queries on one triangle (a, b, c), the building blocks of TriangleMesh: the nearest point
// and the solid angle it subtends (for the generalized winding number).
#include <Eigen/Core>

namespace gcsph::geometry {

// The point of the triangle nearest to x (Ericson, Real-Time Collision Detection, 5.1.5:
// the Voronoi regions of the vertices, then of the edges, else the interior). Works for any
// non-degenerate triangle; exact to round-off.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                       const Eigen::Vector3d& x);

// The signed solid angle the triangle subtends at x, positive where x sees it
// counter-clockwise, i.e. x behind the triangle's normal (Van Oosterom and Strackee 1983,
// tan(Omega/2) = a.(b x c) / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|), a, b, c relative
// to x). Summed over a closed outward mesh and divided by 4 pi it is the winding number:
// 1 inside, 0 outside, 1/2 on the surface, and it varies smoothly near edges and vertices,
// so no ray can slip through a crack between triangles.
double solidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& x);

}  // namespace gcsph::geometry
