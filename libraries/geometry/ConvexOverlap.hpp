#pragma once
// Whether two convex polyhedra overlap in volume (touching faces, edges or corners do
// not count): the compound's check that its parts are disjoint, which its exact mass
// properties (the sum of the parts) assume.
#include "geometry/ConvexPolyhedron.hpp"

namespace gcsph::geometry {

// The separating axis test: two convex polyhedra are disjoint (or touch) iff their
// projections on some face normal of either, or on some cross product of an edge of each,
// do not overlap. Returns the smallest overlap of the projections over those axes:
// <= 0 up to round-off means disjoint or touching, a positive value is a lower bound of
// the depth by which they interpenetrate (the caller picks the tolerance).
double convexOverlapDepth(const ConvexPolyhedron& a, const ConvexPolyhedron& b);

}  // namespace gcsph::geometry
