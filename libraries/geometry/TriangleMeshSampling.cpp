// TriangleMesh::sampleSurface: large triangles cut into cells by PolygonSampling, small
// ones gathered into patches of about delta0^2 (TriangleMesh.hpp), so that a finely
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
  for (int t = 0; t < n; ++t)
    if (areas_[t] >= patchArea) {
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
