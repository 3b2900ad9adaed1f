#include "geometry/TriangleMesh.hpp"

#include "core/Error.hpp"
#include "geometry/PolyhedronMassProperties.hpp"
#include "geometry/TriangleGeometry.hpp"
#include "geometry/TriangleShadow.hpp"
#include "geometry/VertexWelding.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <unordered_map>

namespace gcsph::geometry {

namespace {

std::string pointText(const Eigen::Vector3d& x)
{
  std::ostringstream os;
  os.precision(9);
  os << "(" << x.x() << " " << x.y() << " " << x.z() << ")";
  return os.str();
}

// "triangle t [(x y z) (x y z) (x y z)]", from the given vertex list.
std::string triangleWithVertices(int t, const Triangle& tri, const std::vector<Eigen::Vector3d>& v)
{
  std::string s = "triangle " + std::to_string(t) + " [";
  for (int k = 0; k < 3; ++k) {
    if (k) s += " ";
    s += pointText(v[tri[k]]);
  }
  return s + "]";
}

std::uint64_t edgeKey(int a, int b)
{
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

}  // namespace

TriangleMesh::TriangleMesh(std::vector<Eigen::Vector3d> vertices, std::vector<Triangle> triangles,
                           std::string source, TriangleMeshOptions options)
    : source_(std::move(source)), triangles_(std::move(triangles))
{
  validate(std::move(vertices), options);
  checkTopology();
  checkOrientation();
  std::vector<std::vector<int>> faces;
  faces.reserve(triangles_.size());
  for (const auto& t : triangles_) faces.push_back({t[0], t[1], t[2]});
  massProperties_ = polyhedronMassProperties(vertices_, faces);
  for (auto& n : options.notes) notes_.push_back(std::move(n));
}

std::string TriangleMesh::describe() const
{
  return "triangle mesh '" + source_ + "'";
}

void TriangleMesh::fail(const std::string& what) const
{
  throw core::Error(describe() + ": " + what);
}

std::string TriangleMesh::triangleText(int t) const
{
  return triangleWithVertices(t, triangles_[t], vertices_);
}

void TriangleMesh::validate(std::vector<Eigen::Vector3d> input, const TriangleMeshOptions& options)
{
  std::ostringstream os;
  os.precision(6);
  if (triangles_.empty()) fail("has no triangles; it must be a closed surface around the solid");
  if (!(options.weldTolerance >= 0.0) || !std::isfinite(options.weldTolerance))
    fail("the weld tolerance " + std::to_string(options.weldTolerance) + " must be zero or positive");
  std::vector<bool> used(input.size(), false);
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (int v : triangles_[t]) {
      if (v < 0 || v >= static_cast<int>(input.size()))
        fail("triangle " + std::to_string(t) + " (" + std::to_string(triangles_[t][0]) + " " +
             std::to_string(triangles_[t][1]) + " " + std::to_string(triangles_[t][2]) + ") refers to vertex " +
             std::to_string(v) + ", but there are " + std::to_string(input.size()) + " vertices (0-based)");
      used[v] = true;
    }
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (int v : triangles_[t])
      if (!input[v].allFinite())
        fail(triangleWithVertices(static_cast<int>(t), triangles_[t], input) +
             " has a vertex that is not a finite number; repair or re-export the geometry");

  bool first = true;
  for (std::size_t v = 0; v < input.size(); ++v) {
    if (!used[v]) continue;
    if (first) box_.min = box_.max = input[v];
    box_.extend(input[v]);
    first = false;
  }
  const double diagonal = box_.extent().norm();
  if (!(diagonal > 0.0)) fail("all vertices coincide at " + pointText(box_.min));
  tolerance_ = 1e-9 * diagonal;
  const double weld = options.weldTolerance * diagonal;

  const std::size_t usedCount = static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
  WeldedVertices welded = weldVertices(input, used, weld);
  vertices_ = std::move(welded.vertices);
  for (auto& t : triangles_)
    for (int& v : t) v = welded.index[v];
  if (vertices_.size() < usedCount) {
    os << "joined " << usedCount - vertices_.size() << " duplicate vertices (closer than " << weld << "), "
       << vertices_.size() << " left";
    notes_.push_back(os.str());
    os.str("");
  }

  normals_.reserve(triangles_.size());
  areas_.reserve(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const Triangle& tri = triangles_[t];
    const int ti = static_cast<int>(t);
    for (int k = 0; k < 3; ++k)
      if (tri[k] == tri[(k + 1) % 3]) {
        os << triangleWithVertices(ti, tri, vertices_) << " is degenerate (zero area): two of its vertices are the "
           << "same point (closer than the weld tolerance " << weld << "); remove it or repair the mesh";
        fail(os.str());
      }
    const Eigen::Vector3d& a = vertices_[tri[0]];
    const Eigen::Vector3d& b = vertices_[tri[1]];
    const Eigen::Vector3d& c = vertices_[tri[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double twiceArea = cross.norm();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const double height = twiceArea / longest;
    if (!(twiceArea > 0.0) || height <= weld) {
      os << triangleWithVertices(ti, tri, vertices_) << " is degenerate (zero area): its vertices lie on a line (height "
         << height << ", weld tolerance " << weld << "); remove it or repair the mesh";
      fail(os.str());
    }
    normals_.push_back(cross / twiceArea);
    areas_.push_back(0.5 * twiceArea);
    surfaceArea_ += 0.5 * twiceArea;
  }
}

void TriangleMesh::checkTopology()
{
  // Every undirected edge with the (triangle, side) pairs that use it.
  std::unordered_map<std::uint64_t, std::vector<std::pair<int, int>>> uses;
  uses.reserve(3 * triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (int k = 0; k < 3; ++k)
      uses[edgeKey(triangles_[t][k], triangles_[t][(k + 1) % 3])].push_back({static_cast<int>(t), k});

  // How many edges of triangle t run the same way as the neighbour's: 3 for a lone
  // reversed triangle, 1 for each of its neighbours.
  auto sameWayCount = [&](int t) {
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = triangles_[t][k];
      for (const auto& [u, j] : uses.at(edgeKey(a, triangles_[t][(k + 1) % 3])))
        if (u != t && triangles_[u][j] == a) ++n;
    }
    return n;
  };

  neighbours_.assign(triangles_.size(), {-1, -1, -1});
  for (std::size_t ts = 0; ts < triangles_.size(); ++ts) {
    const int t = static_cast<int>(ts);
    for (int k = 0; k < 3; ++k) {
      const int a = triangles_[t][k], b = triangles_[t][(k + 1) % 3];
      const auto& list = uses.at(edgeKey(a, b));
      const std::string edge = pointText(vertices_[a]) + " - " + pointText(vertices_[b]);
      if (list.size() == 1)
        fail("the surface is not closed: edge " + edge + " of " + triangleText(t) +
             " belongs to no other triangle (a hole in the surface); close it, e.g. by repairing the mesh in the CAD "
             "tool or in MeshLab");
      if (list.size() > 2) {
        std::string others;
        for (const auto& use : list) {
          if (!others.empty()) others += ", ";
          others += std::to_string(use.first);
        }
        fail("edge " + edge + " of " + triangleText(t) + " is shared by " + std::to_string(list.size()) +
             " triangles (" + others +
             "), not 2: the surface is not a manifold (solids touching along an edge, or a repeated triangle); make "
             "it one closed surface per solid");
      }
      const auto& [u, j] = list[0].first == t && list[0].second == k ? list[1] : list[0];
      if (triangles_[u][j] == a) {
        const int lo = std::min(t, u), hi = std::max(t, u);
        const int odd = sameWayCount(hi) > sameWayCount(lo) ? hi : lo;
        fail("the orientation is inconsistent: " + triangleText(lo) + " and " + triangleText(hi) +
             " both run along edge " + pointText(vertices_[a]) + " -> " + pointText(vertices_[b]) +
             " in the same direction; triangle " + std::to_string(odd) +
             " looks reversed: order every triangle counter-clockwise seen from outside");
      }
      neighbours_[t][k] = u;
    }
  }
}

void TriangleMesh::checkOrientation()
{
  // Connected pieces (across edges) and their signed volumes, about the box centre.
  const int n = triangleCount();
  std::vector<int> piece(n, -1);
  std::vector<int> firstTriangle;
  for (int s = 0; s < n; ++s) {
    if (piece[s] >= 0) continue;
    const int id = static_cast<int>(firstTriangle.size());
    firstTriangle.push_back(s);
    std::vector<int> stack{s};
    piece[s] = id;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int u : neighbours_[t])
        if (piece[u] < 0) {
          piece[u] = id;
          stack.push_back(u);
        }
    }
  }
  const Eigen::Vector3d o = 0.5 * (box_.min + box_.max);
  std::vector<double> volume(firstTriangle.size(), 0.0);
  for (int t = 0; t < n; ++t) {
    const auto& tri = triangles_[t];
    volume[piece[t]] += (vertices_[tri[0]] - o).dot((vertices_[tri[1]] - o).cross(vertices_[tri[2]] - o)) / 6.0;
  }
  std::ostringstream os;
  os.precision(6);
  auto flipMessage = [&](int p, const std::string& what) {
    const int t = firstTriangle[p];
    os << what << " (signed volume " << volume[p] << " < 0; e.g. " << triangleText(t) << " has its normal "
       << pointText(normals_[t]) << " pointing into the solid): flip it, i.e. reverse the vertex order of every "
       << "triangle (in the CAD tool, or MeshLab's 'Invert Faces Orientation')";
    return os.str();
  };
  if (firstTriangle.size() == 1) {
    if (volume[0] < 0.0) fail(flipMessage(0, "the triangles are oriented inward"));
  } else {
    // A piece of negative volume must be a cavity (inside exactly one other piece); one of
    // positive volume must be inside none (or inside a cavity, which cancels).
    for (std::size_t p = 0; p < firstTriangle.size(); ++p) {
      const auto& tri = triangles_[firstTriangle[p]];
      const Eigen::Vector3d x = (vertices_[tri[0]] + vertices_[tri[1]] + vertices_[tri[2]]) / 3.0;
      double w = 0.0;
      for (int t = 0; t < n; ++t)
        if (piece[t] != static_cast<int>(p)) {
          const auto& u = triangles_[t];
          w += solidAngle(vertices_[u[0]], vertices_[u[1]], vertices_[u[2]], x);
        }
      w /= 4.0 * std::numbers::pi;
      const double expected = volume[p] < 0.0 ? 1.0 : 0.0;
      if (std::abs(w - expected) > 0.25) {
        if (volume[p] < 0.0 && std::abs(w) < 0.25)
          fail(flipMessage(static_cast<int>(p), "the separate piece of the surface that holds " +
                                                    triangleText(firstTriangle[p]) +
                                                    " is oriented inward and is not a cavity inside another piece"));
        os << "the separate piece of the surface that holds " << triangleText(firstTriangle[p])
           << " lies inside, on or across another piece (winding number " << w << " there, expected " << expected
           << "); overlapping solids would count their common volume twice: join them into one closed surface";
        fail(os.str());
      }
    }
  }
  double total = 0.0;
  for (double v : volume) total += v;
  if (!(total > 0.0)) {
    os << "encloses no volume (signed volume " << total << "); it must be a closed surface oriented outward";
    fail(os.str());
  }
}

double TriangleMesh::windingNumber(const Eigen::Vector3d& x) const
{
  double w = 0.0;
  for (const auto& t : triangles_) w += solidAngle(vertices_[t[0]], vertices_[t[1]], vertices_[t[2]], x);
  return w / (4.0 * std::numbers::pi);
}

bool TriangleMesh::inside(const Eigen::Vector3d& x) const
{
  if (((x - box_.min).array() < -tolerance_).any() || ((x - box_.max).array() > tolerance_).any()) return false;
  return windingNumber(x) > 0.5;
}

SurfacePoint TriangleMesh::closestSurfacePoint(const Eigen::Vector3d& x) const
{
  return nearestOnPieces(
      x, triangles_.size(),
      [&](std::size_t t) {
        const auto& tri = triangles_[t];
        return closestPointOnTriangle(vertices_[tri[0]], vertices_[tri[1]], vertices_[tri[2]], x);
      },
      [&](std::size_t t) { return normals_[t]; }, inside(x), tolerance_);
}

double TriangleMesh::projectedArea(const Eigen::Vector3d& direction) const
{
  const Eigen::Vector3d d = unitDirection(direction, describe() + ", projected area");
  return triangleShadowArea(vertices_, triangles_, d, tolerance_);
}

}  // namespace gcsph::geometry
