#pragma once
// Particles on a flat convex face at spacing about delta0, as the paper meshes polyhedra
// (section 2.6 of the paper: "a bilinear mesh is used for any face that is rectangular,
// while other faces are decomposed into triangular subsections"). Each particle sits at
// the centroid of its cell and carries the cell's exact area, so the areas of a face add
// up to its area to round-off (NUMERICS.md 2.6 asks 1 %).
#include "geometry/PlanarPolygon.hpp"
#include "geometry/SurfaceSamples.hpp"

namespace gcsph::geometry {

// Quadrilateral p0 p1 p2 p3 (convex, counter-clockwise around the unit normal): the
// bilinear map of the unit square, cut into rows along the pair of opposite sides whose
// lengths differ more (p0p1 and p3p2 unless p0p3 and p1p2 differ more), as many rows as
// round(longer of the other two sides / delta0), and each row into round(its mid-line
// length / delta0) cells (at least 1). A rectangle gets the plain bilinear grid; a
// trapezoid (the ring's caps) keeps its spacing where it narrows. The cells are the
// quadrilaterals between straight iso-lines of the map, so they tile the face.
void sampleQuadrilateral(const Polygon& quad, const Eigen::Vector3d& normal, double delta0, SurfaceSamples& out);

// Any convex polygon: the fan of triangles from its centroid, meshed in bands parallel
// to each triangle's base (the polygon's edge): band k of all triangles together is the
// ring between the polygon scaled by k/n and (k+1)/n about its centroid, with
// n = round(2 A / (P delta0)) (2A/P: the mean distance of the edges from the centroid).
// Each ring is cut along its length into cells of about delta0, across triangle
// boundaries, so the small triangles near the centroid are not over-sampled (a
// per-triangle mesh would put a particle in every one of them). Alternate rings are
// offset by half a cell.
void sampleByBands(const Polygon& polygon, const Eigen::Vector3d& normal, double delta0, SurfaceSamples& out);

// Quadrilaterals bilinearly, other polygons by bands.
void samplePolygon(const Polygon& polygon, const Eigen::Vector3d& normal, double delta0, SurfaceSamples& out);

}  // namespace gcsph::geometry
