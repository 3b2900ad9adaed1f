#pragma once
// Planar polygons in 3D: a face of a polyhedron, a piece of one, or a shadow. A polygon is
// its vertex list, counter-clockwise seen from the side its `normal` points to (for a face:
// seen from outside the solid, the convention of ConvexPolyhedron).
#include <Eigen/Core>
#include <vector>

namespace gcsph::geometry {

using Polygon = std::vector<Eigen::Vector3d>;

// Newell's normal: twice the vector area of the polygon (its direction is the normal the
// vertices turn counter-clockwise around; exact for planar polygons, a best fit otherwise).
Eigen::Vector3d newellNormal(const Polygon& p);

// Signed area along the unit `normal` (positive for counter-clockwise) and the centroid
// of the enclosed area, for simple polygons (convex or not), by a triangle fan from the
// first vertex. A polygon of zero area gets the mean of its vertices as centroid.
struct AreaCentroid {
  double area = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};
AreaCentroid areaCentroid(const Polygon& p, const Eigen::Vector3d& normal);

// The point of a convex planar polygon (with its unit normal) nearest to x.
Eigen::Vector3d closestPointOnConvexPolygon(const Polygon& p, const Eigen::Vector3d& normal, const Eigen::Vector3d& x);

// The point of the segment [a, b] nearest to x.
Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& x);

}  // namespace gcsph::geometry
