// TriangleMesh::sampleSurface: large triangles cut into cells by PolygonSampling (coplanar
// pairs as quadrilaterals), small ones gathered into patches of about delta0^2 (TriangleMesh.hpp), so that a finely
// tessellated STL surface does not get a particle in every one of its triangles.
#include "geometry/PolygonSampling.hpp"
#include "geometry/TriangleGeometry.hpp"
#include "geometry/TriangleMesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

namespace gcsph::geometry {

SurfaceSamples TriangleMesh::sampleSurface(double delta0) const
{
  checkSamplingSpacing(delta0, surfaceArea_, describe());
  const double patchArea = delta0 * delta0;
  // Patches keep to one side of a feature edge: their normals stay within 30 degrees of the
  // first triangle's, so a mean normal never points off a sharp edge.
  const double cosLimit = std::cos(std::numbers::pi / 6.0);
  const int n = triangleCount();
  auto vertex = [&](int t, int k) -> const Eigen::Vector3d& { return vertices_[triangles_[t][k]]; };
  auto centroid = [&](int t) { return Eigen::Vector3d((vertex(t, 0) + vertex(t, 1) + vertex(t, 2)) / 3.0); };

  SurfaceSamples out;
  std::vector<char> done(n, 0);
  // Two large coplanar triangles that share their longest edge and make a convex
  // quadrilateral (a rectangle split along its diagonal, as CAD exports every flat face)
  // are sampled as that quadrilateral: the bilinear grid of ConvexPolyhedron's faces
  // instead of two banded triangles that crowd particles along the diagonal.
  auto longestSide = [&](int t) {
    int k = 0;
    double best = -1.0;
    for (int j = 0; j < 3; ++j) {
      const double l = (vertex(t, (j + 1) % 3) - vertex(t, j)).squaredNorm();
      if (l > best) best = l, k = j;
    }
    return k;
  };
  for (int t = 0; t < n; ++t) {
    if (done[t] || areas_[t] < patchArea) continue;
    const int k = longestSide(t);
    const int u = neighbours_[t][k];
    if (u > t && !done[u] && areas_[u] >= patchArea && normals_[t].dot(normals_[u]) > 1.0 - 1e-10 &&
        neighbours_[u][longestSide(u)] == t) {
      // t = (q r p) from its side k, u runs r -> q; s is u's third vertex.
      const Eigen::Vector3d& q = vertex(t, k);
      const Eigen::Vector3d& r = vertex(t, (k + 1) % 3);
      const Eigen::Vector3d& p = vertex(t, (k + 2) % 3);
      int m = 0;
      while (triangles_[u][m] == triangles_[t][k] || triangles_[u][m] == triangles_[t][(k + 1) % 3]) ++m;
      const Eigen::Vector3d& sv = vertex(u, m);
      const Polygon quad{p, q, sv, r};
      const Eigen::Vector3d normal = (areas_[t] * normals_[t] + areas_[u] * normals_[u]).normalized();
      bool convex = std::abs(normal.dot(sv - p)) <= tolerance_;
      for (int j = 0; j < 4 && convex; ++j)
        convex = (quad[(j + 1) % 4] - quad[j]).cross(quad[(j + 2) % 4] - quad[(j + 1) % 4]).dot(normal) > 0.0;
      if (convex) {
        sampleQuadrilateral(quad, normal, delta0, out);
        done[t] = done[u] = 1;
        continue;
      }
    }
    samplePolygon({vertex(t, 0), vertex(t, 1), vertex(t, 2)}, normals_[t], delta0, out);
    done[t] = 1;
  }

  std::vector<int> queued(n, -1);  // the seed whose queue holds the triangle
  using Candidate = std::pair<double, int>;  // (squared distance to the seed's centroid, triangle)
  for (int s = 0; s < n; ++s) {
    if (done[s]) continue;
    const Eigen::Vector3d seedCentre = centroid(s);
    const Eigen::Vector3d& seedNormal = normals_[s];
    std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> front;
    std::vector<int> patch;
    double area = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // sum of A_t x centroid_t
    Eigen::Vector3d vectorArea = Eigen::Vector3d::Zero();
    auto add = [&](int t) {
      done[t] = 1;
      patch.push_back(t);
      area += areas_[t];
      moment += areas_[t] * centroid(t);
      vectorArea += areas_[t] * normals_[t];
      for (int u : neighbours_[t])
        if (!done[u] && queued[u] != s && normals_[u].dot(seedNormal) >= cosLimit) {
          queued[u] = s;
          front.push({(centroid(u) - seedCentre).squaredNorm(), u});
        }
    };
    add(s);
    while (!front.empty()) {
      const int u = front.top().second;
      front.pop();
      if (done[u]) continue;
      // Stop where one more triangle would take the patch further from delta0^2 than it is.
      if (area + 0.5 * areas_[u] > patchArea) break;
      add(u);
    }
    // The particle: the point of the patch nearest its area centroid, the mean normal.
    const Eigen::Vector3d c = moment / area;
    Eigen::Vector3d best = vertex(s, 0);
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int t : patch) {
      const Eigen::Vector3d p = closestPointOnTriangle(vertex(t, 0), vertex(t, 1), vertex(t, 2), c);
      if ((p - c).squaredNorm() < bestDistance) {
        bestDistance = (p - c).squaredNorm();
        best = p;
      }
    }
    out.add(best, vectorArea.normalized(), area);
  }
  return out;
}

}  // namespace gcsph::geometry
