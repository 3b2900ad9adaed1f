#pragma once
// Exact volume, centre of mass and inertia of a closed polyhedron with planar faces ordered
// counter-clockwise seen from outside (NUMERICS.md 2.6: "the divergence theorem on
// polyhedra").
//
// The divergence theorem turns each volume integral of a homogeneous polynomial f of
// degree k into a surface integral, int_V f dV = 1/(k+3) oint f (x - r0).n dS; on a
// planar face (x - r0).n is constant, so each face contributes the integral of f over the
// cone from r0 to that face. We evaluate those cones exactly by cutting each face into a
// fan of triangles, i.e. each cone into tetrahedra (r0, a, b, c) with
//   int 1 = D/6,  int x = D/24 (a+b+c),  int x x^T = D/120 (a a^T + b b^T + c c^T + s s^T),
// D = a.(b x c), s = a+b+c (positions relative to r0, the mean vertex, to keep round-off
// small). Convexity is not needed.
#include "geometry/MassProperties.hpp"

#include <vector>

namespace gcsph::geometry {

MassProperties polyhedronMassProperties(const std::vector<Eigen::Vector3d>& vertices,
                                        const std::vector<std::vector<int>>& faces);

}  // namespace gcsph::geometry
