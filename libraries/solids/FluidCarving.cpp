#include "solids/FluidCarving.hpp"

#include <numeric>

namespace gcsph::solids {

std::size_t FluidCarving::removed() const
{
  return std::accumulate(removedByBody.begin(), removedByBody.end(), std::size_t(0));
}

FluidCarving carveFluid(const std::vector<Vec3d>& positions, const std::vector<PlacedBody>& bodies, double gap)
{
  FluidCarving c;
  c.keep.assign(positions.size(), true);
  c.removedByBody.assign(bodies.size(), 0);
  const double threshold = gap - 1e-9 * 2.0 * gap;  // gap = delta0/2: 1e-9 delta0 of round-off
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    geometry::Aabb box = bodies[b].worldBox();
    box.min.array() -= gap;
    box.max.array() += gap;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      if (!c.keep[i]) continue;
      const Eigen::Vector3d x(positions[i].x, positions[i].y, positions[i].z);
      if ((x.array() < box.min.array()).any() || (x.array() > box.max.array()).any()) continue;
      if (bodies[b].signedDistance(x) < threshold) {
        c.keep[i] = false;
        ++c.removedByBody[b];
      }
    }
  }
  return c;
}

}  // namespace gcsph::solids
