#pragma once
// A body's surface as polygons, for pictures (ParaView: gcsphMeshSolids' VTK/solids_*.vtp):
// the faces of a convex polyhedron, the outer patches of a compound (shared faces left
// out, as in the sampling), the triangles of a mesh, and a latitude-longitude
// tessellation of a sphere (the one shape drawn approximately: bands of about `spacing`,
// at least 8 bands and 16 sectors).
#include "solids/PlacedBody.hpp"

#include <Eigen/Core>
#include <vector>

namespace gcsph::solids {

struct SurfacePolygonMesh {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> polygons;  // counter-clockwise seen from outside
};

// In world coordinates at the body's pose. core::Error for a shape of another kind.
SurfacePolygonMesh bodySurfaceMesh(const PlacedBody& body, double spacing);

}  // namespace gcsph::solids
