#include "geometry/VertexWelding.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace gcsph::geometry {

namespace {

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& k) const
  {
    return static_cast<std::size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
  }
};

}  // namespace

WeldedVertices weldVertices(const std::vector<Eigen::Vector3d>& vertices, const std::vector<bool>& used,
                            double tolerance)
{
  WeldedVertices out;
  out.index.assign(vertices.size(), -1);
  // A cell size of at least the tolerance puts every partner in the 27 cells around; with
  // tolerance 0 any positive size works, since only identical points are joined.
  double cell = tolerance;
  if (!(cell > 0.0)) {
    double m = 0.0;
    for (std::size_t v = 0; v < vertices.size(); ++v)
      if (used[v]) m = std::max(m, vertices[v].cwiseAbs().maxCoeff());
    cell = m > 0.0 ? 1e-6 * m : 1.0;
  }
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> grid;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (!used[v]) continue;
    const Eigen::Vector3d& x = vertices[v];
    const std::array<std::int64_t, 3> key{static_cast<std::int64_t>(std::floor(x.x() / cell)),
                                          static_cast<std::int64_t>(std::floor(x.y() / cell)),
                                          static_cast<std::int64_t>(std::floor(x.z() / cell))};
    int match = -1;
    for (int i = -1; i <= 1 && match < 0; ++i)
      for (int j = -1; j <= 1 && match < 0; ++j)
        for (int k = -1; k <= 1 && match < 0; ++k) {
          const auto it = grid.find({key[0] + i, key[1] + j, key[2] + k});
          if (it == grid.end()) continue;
          for (int w : it->second)
            if ((out.vertices[w] - x).norm() <= tolerance && (match < 0 || w < match)) match = w;
        }
    if (match < 0) {
      match = static_cast<int>(out.vertices.size());
      out.vertices.push_back(x);
      grid[key].push_back(match);
    }
    out.index[v] = match;
  }
  return out;
}

}  // namespace gcsph::geometry
