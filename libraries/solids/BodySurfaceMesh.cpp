#include "solids/BodySurfaceMesh.hpp"

#include "core/Error.hpp"
#include "geometry/CompoundShape.hpp"
#include "geometry/Sphere.hpp"
#include "geometry/TriangleMesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gcsph::solids {

namespace {

void addPolygon(SurfacePolygonMesh& m, const geometry::Polygon& p)
{
  std::vector<int> ids;
  for (const auto& x : p) {
    ids.push_back(static_cast<int>(m.points.size()));
    m.points.push_back(x);
  }
  m.polygons.push_back(std::move(ids));
}

SurfacePolygonMesh sphereMesh(const geometry::Sphere& s, double spacing)
{
  const double pi = std::numbers::pi;
  const int bands = std::max(8, static_cast<int>(std::ceil(pi * s.radius() / spacing)));
  const int sectors = 2 * bands;
  SurfacePolygonMesh m;
  const auto at = [&](double theta, double phi) {
    const Eigen::Vector3d e(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    return Eigen::Vector3d(s.centre() + s.radius() * e);
  };
  m.points.push_back(at(0.0, 0.0));  // north pole, index 0
  for (int k = 1; k < bands; ++k)
    for (int j = 0; j < sectors; ++j) m.points.push_back(at(pi * k / bands, 2.0 * pi * j / sectors));
  const int south = static_cast<int>(m.points.size());
  m.points.push_back(at(pi, 0.0));
  const auto ring = [&](int k, int j) { return 1 + (k - 1) * sectors + (j % sectors); };  // k = 1..bands-1
  for (int j = 0; j < sectors; ++j) {
    m.polygons.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int k = 1; k + 1 < bands; ++k)
      m.polygons.push_back({ring(k, j), ring(k + 1, j), ring(k + 1, j + 1), ring(k, j + 1)});
    m.polygons.push_back({ring(bands - 1, j), south, ring(bands - 1, j + 1)});
  }
  return m;
}

}  // namespace

SurfacePolygonMesh bodySurfaceMesh(const PlacedBody& body, double spacing)
{
  SurfacePolygonMesh m;
  const geometry::Shape& shape = body.shape();
  if (const auto* s = dynamic_cast<const geometry::Sphere*>(&shape)) {
    m = sphereMesh(*s, spacing);
  } else if (const auto* p = dynamic_cast<const geometry::ConvexPolyhedron*>(&shape)) {
    m.points = p->vertices();
    m.polygons = p->faces();
  } else if (const auto* c = dynamic_cast<const geometry::CompoundShape*>(&shape)) {
    for (const auto& patch : c->outerSurface()) addPolygon(m, patch.polygon);
  } else if (const auto* t = dynamic_cast<const geometry::TriangleMesh*>(&shape)) {
    m.points = t->vertices();
    for (const auto& tri : t->triangles()) m.polygons.push_back({tri[0], tri[1], tri[2]});
  } else {
    throw core::Error("no surface polygons for " + shape.describe());
  }
  for (auto& x : m.points) x = body.toWorld(x);
  return m;
}

}  // namespace gcsph::solids
