#pragma once
// Boolean operations on convex planar polygons (PlanarPolygon.hpp), as disjoint convex
// pieces: what the compound needs to find the outer surface of a union of convex parts
// (faces less the parts of them shared with a neighbour, NUMERICS.md 2.6) and the area of
// its shadow (the union of the parts' shadows).
#include "geometry/PlanarPolygon.hpp"

#include <vector>

namespace gcsph::geometry {

// The part of polygon p with m . x <= c (Sutherland-Hodgman against one plane); empty
// when nothing is left. Convex in, convex out.
Polygon clipPolygon(const Polygon& p, const Eigen::Vector3d& m, double c);

// p less q, both convex, in one plane, counter-clockwise around the unit `normal`: the
// difference as disjoint convex pieces (p cut by q's edge lines in turn: the piece outside
// edge k and inside edges 0..k-1). Slivers thinner than about tol (area <= tol x
// perimeter) are dropped, so polygons that only touch along an edge give p back whole.
std::vector<Polygon> subtractConvex(const Polygon& p, const Polygon& q, const Eigen::Vector3d& normal, double tol);

// The convex hull of points projected onto the plane through the origin normal to the unit
// `normal`, counter-clockwise around it (Andrew's monotone chain).
Polygon projectedConvexHull(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& normal);

// The area of the union of convex polygons lying in one plane, counter-clockwise around
// the unit `normal`: each polygon less all those before it, summed.
double unionArea(const std::vector<Polygon>& polygons, const Eigen::Vector3d& normal, double tol);

}  // namespace gcsph::geometry
