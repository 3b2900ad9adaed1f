#include "geometry/WallImages.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace gcsph::geometry {

namespace {

// One coordinate along an axis: its value and whether it was reflected an odd number of
// times (its vectors' component along the axis then flips).
struct Unfolded {
  double x;
  bool flipped;
};

// The coordinates that x takes under repeated reflection in the axis' symmetry faces,
// within reach of the box along the axis; x itself first.
std::vector<Unfolded> unfold(const BoxDomain& domain, int axis, double x, double reach, double tolerance)
{
  std::vector<Unfolded> out{{x, false}};
  double planes[2];
  int count = 0;
  if (domain.faces[2 * axis].type == FaceCondition::symmetry) planes[count++] = domain.min[axis];
  if (domain.faces[2 * axis + 1].type == FaceCondition::symmetry) planes[count++] = domain.max[axis];
  for (std::size_t k = 0; k < out.size(); ++k)  // grows while new coordinates come in
    for (int m = 0; m < count; ++m) {
      const Unfolded u{2.0 * planes[m] - out[k].x, !out[k].flipped};
      if (u.x < domain.min[axis] - reach || u.x > domain.max[axis] + reach) continue;
      const bool known = std::any_of(out.begin(), out.end(),
                                     [&](const Unfolded& v) { return std::abs(v.x - u.x) <= tolerance; });
      if (!known) out.push_back(u);
    }
  return out;
}

double distanceToBox(const BoxDomain& domain, const Vec3d& y)
{
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = std::max({domain.min[a] - y[a], 0.0, y[a] - domain.max[a]});
    d2 += d * d;
  }
  return std::sqrt(d2);
}

}  // namespace

BoundaryLayer wallImages(const BoxDomain& domain, const BoundaryLayer& layer, double reach)
{
  if (!(reach > 0)) throw core::Error("wall images: the reach (support radius) must be positive, got " + std::to_string(reach));
  BoundaryLayer out;
  bool anySymmetry = false;
  for (const FaceSpec& f : domain.faces) anySymmetry = anySymmetry || f.type == FaceCondition::symmetry;
  if (!anySymmetry) return out;
  const Vec3d len = domain.length();
  const double tolerance = 1e-9 * std::max({len.x, len.y, len.z});
  for (std::size_t i = 0; i < layer.position.size(); ++i) {
    if (layer.kind[i] != BoundarySiteKind::wall) continue;
    const Vec3d& x = layer.position[i];
    std::vector<Unfolded> along[3];
    for (int a = 0; a < 3; ++a) along[a] = unfold(domain, a, x[a], reach, tolerance);
    for (const Unfolded& uz : along[2])
      for (const Unfolded& uy : along[1])
        for (const Unfolded& ux : along[0]) {
          const Vec3d y{ux.x, uy.x, uz.x};
          if (norm(y - x) <= tolerance || !(distanceToBox(domain, y) < reach)) continue;
          const bool flip[3] = {ux.flipped, uy.flipped, uz.flipped};
          Vec3d normal = layer.normal[i];
          Vec3d velocity = layer.velocity[i];
          for (int a = 0; a < 3; ++a)
            if (flip[a]) {
              normal[a] = -normal[a];
              velocity[a] = -velocity[a];
            }
          out.position.push_back(y);
          out.normal.push_back(normal);
          out.area.push_back(0.0);
          out.velocity.push_back(velocity);
          out.kind.push_back(BoundarySiteKind::wall);
        }
  }
  return out;
}

BoundaryLayer withWallImages(const BoxDomain& domain, const BoundaryLayer& layer, double reach)
{
  const BoundaryLayer images = wallImages(domain, layer, reach);
  BoundaryLayer out = layer;
  out.position.insert(out.position.end(), images.position.begin(), images.position.end());
  out.normal.insert(out.normal.end(), images.normal.begin(), images.normal.end());
  out.area.insert(out.area.end(), images.area.begin(), images.area.end());
  out.velocity.insert(out.velocity.end(), images.velocity.begin(), images.velocity.end());
  out.kind.insert(out.kind.end(), images.kind.begin(), images.kind.end());
  return out;
}

}  // namespace gcsph::geometry
