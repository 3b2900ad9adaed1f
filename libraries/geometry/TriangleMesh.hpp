#pragma once
// A solid bounded by a closed triangle mesh, as read from STL or OBJ files
// (TriangleMeshReader.hpp; NUMERICS.md 2.6: "closed, oriented; checked on load").
//
// Construction welds vertices closer than `weldTolerance` times the bounding-box diagonal
// (STL stores each triangle with its own vertices), drops unused vertices, then checks what
// the queries rely on and throws core::Error naming the source and the first bad triangle
// (its index in the input and its vertex coordinates):
//  - no triangles; a vertex index out of range; a non-finite vertex;
//  - a degenerate triangle (two vertices welded together, or its height below the weld
//    tolerance);
//  - not closed: an edge that belongs to one triangle only, or to more than two (not a
//    manifold);
//  - inconsistent orientation: two triangles running along an edge in the same direction;
//  - inward orientation: a connected piece of negative signed volume that is not a cavity
//    inside another piece (the message says to flip it), or a piece inside another piece
//    (overlapping solids would count their common volume twice).
// Self-intersections are not detected (that needs a triangle-triangle test over all
// nearby pairs).
//
// Costs, n triangles: inside, closestSurfacePoint and signedDistance go over every
// triangle (O(n) per query; fine for set-up and tests, a bounding-volume hierarchy is the
// step to take when meshes get large); massProperties is exact (divergence theorem,
// PolyhedronMassProperties), computed once; projectedArea is the exact union of the
// projected triangles (TriangleShadow.hpp).
#include "geometry/Shape.hpp"

#include <array>
#include <string>
#include <vector>

namespace gcsph::geometry {

using Triangle = std::array<int, 3>;  // vertex indices, counter-clockwise seen from outside

struct TriangleMeshOptions {
  // Vertices closer than this times the bounding-box diagonal are one vertex.
  double weldTolerance = 1e-7;
  // What the caller did to the data before (the reader's triangulation of polygons), kept
  // in notes() after what the construction did.
  std::vector<std::string> notes;
};

class TriangleMesh final : public Shape {
public:
  // `source` names the mesh in messages: the file it came from, or what built it.
  TriangleMesh(std::vector<Eigen::Vector3d> vertices, std::vector<Triangle> triangles, std::string source,
               TriangleMeshOptions options = {});

  const std::string& source() const { return source_; }
  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }  // welded
  const std::vector<Triangle>& triangles() const { return triangles_; }      // input order
  int triangleCount() const { return static_cast<int>(triangles_.size()); }
  const Eigen::Vector3d& triangleNormal(int t) const { return normals_[t]; }  // unit, outward
  double triangleArea(int t) const { return areas_[t]; }
  // The triangle across edge k (vertices k, k+1) of triangle t.
  int neighbour(int t, int k) const { return neighbours_[t][k]; }
  // The length scale of round-off: 1e-9 of the bounding-box diagonal.
  double tolerance() const { return tolerance_; }
  // What construction did that a user may want in a log (vertices welded, polygons split).
  const std::vector<std::string>& notes() const { return notes_; }

  std::string describe() const override;
  // Generalized winding number > 1/2 (sum of solid angles / 4 pi): robust at edges and
  // vertices, where a ray parity test can count a crossing twice or miss it.
  bool inside(const Eigen::Vector3d& x) const override;
  SurfacePoint closestSurfacePoint(const Eigen::Vector3d& x) const override;
  MassProperties massProperties() const override { return massProperties_; }
  double projectedArea(const Eigen::Vector3d& direction) const override;
  Aabb boundingBox() const override { return box_; }
  double surfaceArea() const override { return surfaceArea_; }
  // Triangles of area >= delta0^2 by PolygonSampling (bands), each particle carrying its
  // cell's exact area; two such coplanar triangles sharing their longest edge and forming a
  // convex quadrilateral (a flat rectangle cut along its diagonal) as that quadrilateral
  // (the bilinear grid); smaller triangles are gathered into patches of about delta0^2
  // (neighbours across edges, nearest first, normals within 30 degrees of the first), one
  // particle per patch at the point of the patch nearest its area centroid, with the
  // patch's mean normal and exact total area. The areas add up to surfaceArea() to
  // round-off either way.
  SurfaceSamples sampleSurface(double delta0) const override;

  // The winding number of the mesh at x (1 inside, 0 outside, 1/2 on the surface).
  double windingNumber(const Eigen::Vector3d& x) const;

private:
  void validate(std::vector<Eigen::Vector3d> input, const TriangleMeshOptions& options);
  void checkTopology();
  void checkOrientation();
  std::string triangleText(int t) const;
  [[noreturn]] void fail(const std::string& what) const;

  std::string source_;
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Triangle> triangles_;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<double> areas_;
  std::vector<std::array<int, 3>> neighbours_;
  std::vector<std::string> notes_;
  Aabb box_;
  double tolerance_ = 0.0;
  double surfaceArea_ = 0.0;
  MassProperties massProperties_;
};

}  // namespace gcsph::geometry
