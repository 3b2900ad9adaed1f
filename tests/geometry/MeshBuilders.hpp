#pragma once
// Triangle meshes for the TriangleMesh tests, built by hand so that the tests do not lean
// on the code under test: the unit cube, an icosphere, the boundary of a set of voxels
// (non-convex solids), and an independent shadow area by casting lines.
#include "RasterShadow.hpp"
#include "geometry/OrthonormalBasis.hpp"
#include "geometry/TriangleMesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace gcsph::geometry::test {

struct MeshData {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
};

// [0,1]^3, 12 triangles counter-clockwise seen from outside.
inline MeshData unitCube()
{
  MeshData m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

// The icosahedron subdivided `levels` times (each triangle into 4), vertices on the sphere
// of radius r about c; 20 * 4^levels triangles.
inline MeshData icosphere(int levels, double r = 1.0, const Eigen::Vector3d& c = Eigen::Vector3d::Zero())
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  MeshData m;
  m.vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (auto& v : m.vertices) v.normalize();
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return mid[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<Triangle> next;
    for (const auto& t : m.triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({t[1], bc, ab});
      next.push_back({t[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  // Outward by construction check: the normal of every triangle points away from the centre.
  for (auto& t : m.triangles) {
    const Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    if (n.dot(m.vertices[t[0]]) < 0.0) std::swap(t[1], t[2]);
  }
  for (auto& v : m.vertices) v = c + r * v;
  return m;
}

// The boundary of a union of unit voxels (cells i, j, k = [i,i+1] x [j,j+1] x [k,k+1]): one
// square per face between a filled and an empty cell, as two triangles. The cells must
// touch only through faces (no two cells sharing only an edge), so the surface is a
// manifold.
inline MeshData voxelSurface(const std::set<std::array<int, 3>>& cells)
{
  MeshData m;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](const std::array<int, 3>& p) {
    const auto it = index.find(p);
    if (it != index.end()) return it->second;
    m.vertices.push_back(Eigen::Vector3d(p[0], p[1], p[2]));
    return index[p] = static_cast<int>(m.vertices.size()) - 1;
  };
  for (const auto& c : cells)
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        std::array<int, 3> nb = c;
        nb[a] += s;
        if (cells.count(nb)) continue;
        // The face square in the two other axes (b, c) with (a, b, c) cyclic, so that
        // e_b x e_c = e_a: counter-clockwise around +e_a, reversed for the -e_a face.
        const int b = (a + 1) % 3, cc = (a + 2) % 3;
        std::array<int, 3> base = c;
        if (s > 0) base[a] += 1;
        std::array<std::array<int, 3>, 4> q{base, base, base, base};
        q[1][b] += 1;
        q[2][b] += 1, q[2][cc] += 1;
        q[3][cc] += 1;
        std::array<int, 4> v{vertex(q[0]), vertex(q[1]), vertex(q[2]), vertex(q[3])};
        if (s < 0) std::swap(v[1], v[3]);
        m.triangles.push_back({v[0], v[1], v[2]});
        m.triangles.push_back({v[0], v[2], v[3]});
      }
  return m;
}

// Whether the line o + t d (any t) crosses triangle (a, b, c) (Moller-Trumbore without
// the sign test on t).
inline bool lineCrossesTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return false;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) return false;
  const double v = d.dot(s.cross(e1)) / det;
  return v >= 0.0 && u + v <= 1.0;
}

// The shadow area of a mesh along the unit d (RasterShadow.hpp).
inline double rasterMeshShadow(const MeshData& m, const Eigen::Vector3d& d, int n)
{
  return rasterShadow(m.vertices, d, n, [&](const Eigen::Vector3d& o) {
    return std::any_of(m.triangles.begin(), m.triangles.end(), [&](const auto& t) {
      return lineCrossesTriangle(o, d, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
    });
  });
}

// The volume of a closed outward mesh as the sum of the cones from the origin over its
// triangles, A_t (n_t . a_t) / 3: a different route from the tetrahedra of
// PolyhedronMassProperties, for checking it.
inline double coneVolume(const MeshData& m)
{
  double v = 0.0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    const Eigen::Vector3d cross = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
    v += 0.5 * cross.norm() * cross.normalized().dot(a) / 3.0;
  }
  return v;
}

}  // namespace gcsph::geometry::test
