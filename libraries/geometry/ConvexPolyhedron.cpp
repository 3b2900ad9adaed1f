#include "geometry/ConvexPolyhedron.hpp"

#include "core/Error.hpp"
#include "geometry/PolygonClipping.hpp"
#include "geometry/PolygonSampling.hpp"
#include "geometry/PolyhedronMassProperties.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace gcsph::geometry {

namespace {

std::string faceText(const std::vector<int>& f)
{
  std::ostringstream os;
  os << "(";
  for (std::size_t i = 0; i < f.size(); ++i) os << (i ? " " : "") << f[i];
  os << ")";
  return os.str();
}

}  // namespace

ConvexPolyhedron::ConvexPolyhedron(std::vector<Eigen::Vector3d> vertices, std::vector<std::vector<int>> faces,
                                   std::string name)
    : name_(std::move(name)), vertices_(std::move(vertices)), faces_(std::move(faces))
{
  validate();
  massProperties_ = polyhedronMassProperties(vertices_, faces_);
}

std::string ConvexPolyhedron::describe() const
{
  return "convex polyhedron '" + name_ + "'";
}

void ConvexPolyhedron::validate()
{
  const std::string who = describe();
  auto fail = [&](const std::string& what) { throw core::Error(who + ": " + what); };
  std::ostringstream os;
  os.precision(10);

  if (vertices_.size() < 4 || faces_.size() < 4)
    fail("needs at least 4 vertices and 4 faces to enclose a volume (got " + std::to_string(vertices_.size()) +
         " vertices, " + std::to_string(faces_.size()) + " faces)");
  box_.min = box_.max = vertices_[0];
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    if (!vertices_[v].allFinite()) fail("vertex " + std::to_string(v) + " is not finite");
    box_.extend(vertices_[v]);
  }
  const double scale = box_.extent().norm();
  if (!(scale > 0.0)) fail("all vertices coincide");
  tolerance_ = 1e-9 * scale;

  // Indices, then closedness and orientation through the directed edges: a closed,
  // consistently oriented surface uses every edge once in each direction.
  std::vector<bool> used(vertices_.size(), false);
  std::map<std::pair<int, int>, int> directed;  // (from, to) -> face
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const auto& face = faces_[f];
    const std::string fname = "face " + std::to_string(f) + " " + faceText(face);
    if (face.size() < 3) fail(fname + " has fewer than 3 vertices");
    std::set<int> distinct;
    for (int v : face) {
      if (v < 0 || v >= static_cast<int>(vertices_.size()))
        fail(fname + " refers to vertex " + std::to_string(v) + ", but there are " + std::to_string(vertices_.size()) +
             " vertices (0-based)");
      if (!distinct.insert(v).second) fail(fname + " lists vertex " + std::to_string(v) + " twice");
      used[v] = true;
    }
    for (std::size_t i = 0; i < face.size(); ++i) {
      const std::pair<int, int> e{face[i], face[(i + 1) % face.size()]};
      const auto [it, fresh] = directed.emplace(e, static_cast<int>(f));
      if (!fresh)
        fail("faces " + std::to_string(it->second) + " and " + std::to_string(f) + " both run along edge " +
             std::to_string(e.first) + " -> " + std::to_string(e.second) +
             " in the same direction: order every face counter-clockwise seen from outside");
    }
  }
  for (std::size_t v = 0; v < vertices_.size(); ++v)
    if (!used[v]) fail("vertex " + std::to_string(v) + " belongs to no face");
  for (const auto& [e, f] : directed) {
    if (!directed.count({e.second, e.first}))
      fail("the surface is not closed: edge " + std::to_string(e.first) + " - " + std::to_string(e.second) +
           " of face " + std::to_string(f) + " " + faceText(faces_[f]) + " belongs to no other face");
    if (e.first < e.second) edges_.push_back(e);
  }

  // Geometry of each face: plane, planarity, convexity within the plane.
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const auto& face = faces_[f];
    const std::string fname = "face " + std::to_string(f) + " " + faceText(face);
    Polygon poly;
    for (int v : face) poly.push_back(vertices_[v]);
    const Eigen::Vector3d newell = newellNormal(poly);
    const double area = 0.5 * newell.norm();
    if (!(area > tolerance_ * scale)) fail(fname + " has zero area");
    const Eigen::Vector3d n = newell.normalized();
    const AreaCentroid ac = areaCentroid(poly, n);
    const double offset = n.dot(ac.centroid);
    for (std::size_t i = 0; i < face.size(); ++i) {
      const double d = n.dot(poly[i]) - offset;
      if (std::abs(d) > tolerance_) {
        os.str("");
        os << fname << " is not planar: vertex " << face[i] << " lies " << std::abs(d)
           << " from the plane of the face (tolerance " << tolerance_
           << "); put its vertices on one plane or split it into triangles";
        fail(os.str());
      }
      const Eigen::Vector3d& a = poly[i];
      const Eigen::Vector3d& b = poly[(i + 1) % poly.size()];
      const Eigen::Vector3d& c = poly[(i + 2) % poly.size()];
      if ((b - a).cross(c - b).dot(n) < -tolerance_ * scale)
        fail(fname + " is not convex at vertex " + std::to_string(face[(i + 1) % face.size()]) +
             ": split it into convex faces");
    }
    facePolygons_.push_back(std::move(poly));
    normals_.push_back(n);
    offsets_.push_back(offset);
    areas_.push_back(area);
  }

  // Orientation, then convexity of the solid.
  double volume = 0.0;
  for (std::size_t f = 0; f < faces_.size(); ++f) volume += areas_[f] * offsets_[f] / 3.0;
  if (!(volume > 0.0))
    fail("the faces are ordered clockwise seen from outside (the volume comes out negative); reverse the vertex "
         "order of every face");
  for (std::size_t f = 0; f < faces_.size(); ++f)
    for (std::size_t v = 0; v < vertices_.size(); ++v) {
      const double d = normals_[f].dot(vertices_[v]) - offsets_[f];
      if (d > tolerance_) {
        os.str("");
        os << "is not convex: vertex " << v << " lies " << d << " outside the plane of face " << f << " "
           << faceText(faces_[f]) << "; describe a non-convex solid as a compound of convex parts";
        fail(os.str());
      }
    }
}

bool ConvexPolyhedron::inside(const Eigen::Vector3d& x) const
{
  for (std::size_t f = 0; f < normals_.size(); ++f)
    if (normals_[f].dot(x) > offsets_[f]) return false;
  return true;
}

SurfacePoint ConvexPolyhedron::closestSurfacePoint(const Eigen::Vector3d& x) const
{
  return nearestOnPieces(
      x, facePolygons_.size(),
      [&](std::size_t f) { return closestPointOnConvexPolygon(facePolygons_[f], normals_[f], x); },
      [&](std::size_t f) { return normals_[f]; }, inside(x), tolerance_);
}

double ConvexPolyhedron::signedDistance(const Eigen::Vector3d& x) const
{
  // Inside, the nearest face is the one whose plane is nearest (the largest inscribed
  // ball touches it); outside the polygons decide.
  double maxPlane = -std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < normals_.size(); ++f) maxPlane = std::max(maxPlane, normals_[f].dot(x) - offsets_[f]);
  if (maxPlane <= 0.0) return maxPlane;
  return closestSurfacePoint(x).signedDistance;
}

double ConvexPolyhedron::projectedArea(const Eigen::Vector3d& direction) const
{
  const Eigen::Vector3d d = unitDirection(direction, describe() + ", projected area");
  double a = 0.0;
  for (std::size_t f = 0; f < normals_.size(); ++f) a += std::abs(normals_[f].dot(d)) * areas_[f];
  return 0.5 * a;
}

double ConvexPolyhedron::surfaceArea() const
{
  double a = 0.0;
  for (double fa : areas_) a += fa;
  return a;
}

SurfaceSamples ConvexPolyhedron::sampleSurface(double delta0) const
{
  checkSamplingSpacing(delta0, surfaceArea(), describe());
  SurfaceSamples out;
  for (std::size_t f = 0; f < facePolygons_.size(); ++f) samplePolygon(facePolygons_[f], normals_[f], delta0, out);
  return out;
}

ConvexPolyhedron ConvexPolyhedron::transformed(const Eigen::Isometry3d& pose, std::string name) const
{
  std::vector<Eigen::Vector3d> moved;
  moved.reserve(vertices_.size());
  for (const auto& v : vertices_) moved.push_back(pose * v);
  return ConvexPolyhedron(std::move(moved), faces_, name.empty() ? name_ : std::move(name));
}

Polygon ConvexPolyhedron::shadow(const Eigen::Vector3d& d) const
{
  return projectedConvexHull(vertices_, d);
}

}  // namespace gcsph::geometry
