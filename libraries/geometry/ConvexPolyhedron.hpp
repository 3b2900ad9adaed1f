#pragma once
// A convex polyhedron: vertices and planar faces, each face a list of vertex indices
// counter-clockwise seen from outside (NUMERICS.md 2.6; the paper's 12-sided cylinder).
// The constructor checks what the rest relies on and throws core::Error naming the face,
// edge or vertex otherwise: at least 4 vertices and 4 faces, faces of 3 or more distinct
// valid indices, every vertex used, closed (each edge shared by exactly two faces, once in
// each direction, which is also consistent orientation), planar faces (every vertex within
// 1e-9 times the bounding-box diagonal of its face's plane), convex faces, non-zero face
// areas, outward orientation (positive volume) and convexity (every vertex behind every
// face's plane).
#include "geometry/PlanarPolygon.hpp"
#include "geometry/Shape.hpp"

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace gcsph::geometry {

class ConvexPolyhedron final : public Shape {
public:
  ConvexPolyhedron(std::vector<Eigen::Vector3d> vertices, std::vector<std::vector<int>> faces,
                   std::string name = "convexPolyhedron");

  const std::string& name() const { return name_; }
  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  const std::vector<std::vector<int>>& faces() const { return faces_; }
  int faceCount() const { return static_cast<int>(faces_.size()); }
  const Polygon& facePolygon(int f) const { return facePolygons_[f]; }
  const Eigen::Vector3d& faceNormal(int f) const { return normals_[f]; }  // unit, outward
  double faceOffset(int f) const { return offsets_[f]; }                  // faceNormal . x on the face plane
  double faceArea(int f) const { return areas_[f]; }
  // Each undirected edge once, as (lower, higher) vertex index.
  const std::vector<std::pair<int, int>>& edges() const { return edges_; }
  // The length scale of round-off tolerances: 1e-9 of the bounding-box diagonal.
  double tolerance() const { return tolerance_; }
  // The same polyhedron moved rigidly (faces keep their order and orientation).
  ConvexPolyhedron transformed(const Eigen::Isometry3d& pose, std::string name = {}) const;
  // Its shadow on the plane through the origin normal to the unit direction d: a convex
  // polygon counter-clockwise around d.
  Polygon shadow(const Eigen::Vector3d& d) const;

  std::string describe() const override;
  bool inside(const Eigen::Vector3d& x) const override;
  SurfacePoint closestSurfacePoint(const Eigen::Vector3d& x) const override;
  double signedDistance(const Eigen::Vector3d& x) const override;
  MassProperties massProperties() const override { return massProperties_; }
  // 1/2 sum_f |n_f . d| A_f: a convex body's shadow is covered twice, once by the faces
  // that look towards d and once by those that look away.
  double projectedArea(const Eigen::Vector3d& direction) const override;
  Aabb boundingBox() const override { return box_; }
  double surfaceArea() const override;
  // Every face by PolygonSampling (bilinear quadrilaterals, bands for the rest).
  SurfaceSamples sampleSurface(double delta0) const override;

private:
  void validate();

  std::string name_;
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::vector<int>> faces_;
  std::vector<Polygon> facePolygons_;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<double> offsets_;
  std::vector<double> areas_;
  std::vector<std::pair<int, int>> edges_;
  Aabb box_;
  double tolerance_ = 0.0;
  MassProperties massProperties_;
};

}  // namespace gcsph::geometry
