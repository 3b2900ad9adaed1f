#include "solids/BodyPlacementChecks.hpp"

#include "core/Error.hpp"
#include "geometry/ConvexOverlap.hpp"
#include "geometry/Sphere.hpp"
#include "solids/PlacedBody.hpp"

#include <algorithm>
#include <sstream>

namespace gcsph::solids {

namespace {

std::string number(double v)
{
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

const geometry::Sphere* asSphere(const BodyDefinition& b)
{
  return dynamic_cast<const geometry::Sphere*>(b.shape.get());
}

// A sphere (world centre, radius) against the convex parts of another body.
bool sphereOverlapsParts(const Eigen::Vector3d& centre, double radius,
                         const std::vector<geometry::ConvexPolyhedron>& parts, double tol)
{
  for (const auto& p : parts)
    if (p.signedDistance(centre) < radius - tol) return true;
  return false;
}

// Samples of `a` more than tol inside `b`.
bool samplesInside(const PlacedBody& a, const PlacedBody& b, double delta0, double tol)
{
  const geometry::SurfaceSamples s = a.shape().sampleSurface(delta0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d x = a.toWorld(Eigen::Vector3d(s.position[i].x, s.position[i].y, s.position[i].z));
    if (b.signedDistance(x) < -tol) return true;
  }
  return false;
}

bool overlap(const BodyDefinition& da, const BodyDefinition& db, double delta0, double tol)
{
  const PlacedBody a(da), b(db);
  const geometry::Sphere* sa = asSphere(da);
  const geometry::Sphere* sb = asSphere(db);
  if (sa && sb)
    return (a.toWorld(sa->centre()) - b.toWorld(sb->centre())).norm() < sa->radius() + sb->radius() - tol;
  const auto pa = a.worldConvexParts();
  const auto pb = b.worldConvexParts();
  if (sa && !pb.empty()) return sphereOverlapsParts(a.toWorld(sa->centre()), sa->radius(), pb, tol);
  if (sb && !pa.empty()) return sphereOverlapsParts(b.toWorld(sb->centre()), sb->radius(), pa, tol);
  if (!pa.empty() && !pb.empty()) {
    for (const auto& x : pa)
      for (const auto& y : pb)
        if (geometry::convexOverlapDepth(x, y) > tol) return true;
    return false;
  }
  // A triangle mesh on one side: surface samples both ways (a body wholly inside the
  // other has all its samples inside).
  return samplesInside(a, b, delta0, tol) || samplesInside(b, a, delta0, tol);
}

}  // namespace

void checkInsideDomain(const std::vector<BodyDefinition>& bodies, const geometry::BoxDomain& domain, double gap)
{
  const Vec3d len = domain.length();
  const double tol = 1e-9 * std::max({len.x, len.y, len.z});
  for (const BodyDefinition& d : bodies) {
    const PlacedBody p(d);
    for (int f = 0; f < 6; ++f) {
      const int axis = f / 2;
      const bool upper = f % 2 == 1;
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
      // Distance from the solid to the face plane, positive inside the domain.
      const double distance = upper ? domain.max[axis] - p.support(e) : -p.support(-e) - domain.min[axis];
      if (distance >= gap - tol) continue;
      const std::string face(geometry::faceNames[std::size_t(f)]);
      const bool periodic = domain.faces[std::size_t(f)].type == geometry::FaceCondition::periodic;
      std::string what = distance < 0.0    ? "crosses"
                         : distance <= tol ? "touches"
                                           : "comes within " + number(distance) + " m of";
      std::string message = "body '" + d.body.name + "' " + what + " the " + face + " face of the domain (" +
                            std::string(geometry::faceConditionName(domain.faces[std::size_t(f)].type)) +
                            "): every body must keep at least the fluid gap delta0/2 = " + number(gap) +
                            " m from each face";
      if (periodic) message += " (bodies across periodic faces are not supported)";
      throw core::FatalIOError(d.where, message);
    }
  }
}

void checkNoOverlap(const std::vector<BodyDefinition>& bodies, double delta0)
{
  std::vector<geometry::Aabb> boxes;
  for (const BodyDefinition& d : bodies) boxes.push_back(PlacedBody(d).worldBox());
  for (std::size_t j = 0; j < bodies.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      if (!boxes[i].overlaps(boxes[j])) continue;
      const double size = std::max(boxes[i].extent().maxCoeff(), boxes[j].extent().maxCoeff());
      if (overlap(bodies[i], bodies[j], delta0, 1e-9 * size))
        throw core::FatalIOError(bodies[j].where, "body '" + bodies[j].body.name + "' overlaps body '" +
                                                      bodies[i].body.name + "' (defined at " +
                                                      bodies[i].where.str() + "): bodies must not overlap");
    }
}

}  // namespace gcsph::solids
