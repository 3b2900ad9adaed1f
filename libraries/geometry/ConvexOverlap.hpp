#pragma once
// Whether two convex polyhedra overlap in volume (touching faces, edges or corners do
// not count): the compound's check that its parts are disjoint, which its exact mass
// properties (the sum of the parts) assume.
#include "geometry/ConvexPolyhedron.hpp"

namespace gcsph::geometry {

// The separating axis test: two convex polyhedra are disjoint iff their projections on
// some face normal of either, or on some cross product of an edge of each, overlap by
// no more than tol. Returns the smallest overlap over those axes: <= tol means disjoint
// or touching, larger is the depth by which they interpenetrate (at least).
double convexOverlapDepth(const ConvexPolyhedron& a, const ConvexPolyhedron& b);

}  // namespace gcsph::geometry
