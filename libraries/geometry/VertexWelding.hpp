#pragma once
// Joins vertices that lie within a tolerance of each other, as a triangle mesh read from an
// STL file needs before its topology can be checked: STL stores every triangle with its own
// three vertices, so the triangles share edges only once equal vertices are one.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace gcsph::geometry {

struct WeldedVertices {
  std::vector<Eigen::Vector3d> vertices;  // the distinct vertices, in order of first use
  std::vector<int> index;                 // for every input vertex, its welded vertex (-1: unused)
};

// Each vertex joins an earlier kept vertex within `tolerance` (Euclidean distance), found
// through a hash grid of cell size `tolerance` (27 cells per vertex, so the cost is linear
// in the count). `used` marks the vertices to keep; unused ones get index -1. A tolerance of
// 0 joins only identical coordinates. The vertices must be finite.
WeldedVertices weldVertices(const std::vector<Eigen::Vector3d>& vertices, const std::vector<bool>& used,
                            double tolerance);

}  // namespace gcsph::geometry
