#include "solids/PlacedBody.hpp"

#include "geometry/CompoundShape.hpp"
#include "geometry/Sphere.hpp"
#include "geometry/TriangleMesh.hpp"
#include "solids/SolidsDict.hpp"

#include <algorithm>
#include <limits>

namespace gcsph::solids {

PlacedBody::PlacedBody(std::shared_ptr<const geometry::Shape> shape, const Eigen::Vector3d& shapeCentre,
                       const RigidBodyState& state)
    : shape_(std::move(shape)), centre_(shapeCentre)
{
  // x = position + q (X_s - c)
  const Eigen::Matrix3d R = state.orientation.normalized().toRotationMatrix();
  shapeToWorld_ = Eigen::Isometry3d::Identity();
  shapeToWorld_.linear() = R;
  shapeToWorld_.translation() = state.position - R * centre_;
  worldToShape_ = shapeToWorld_.inverse(Eigen::Isometry);
}

PlacedBody::PlacedBody(const BodyDefinition& d) : PlacedBody(d.shape, d.shapeCentre, d.body.state) {}

double PlacedBody::support(const Eigen::Vector3d& direction) const
{
  // d . (R X_s + t) = (R^T d) . X_s + d . t
  const Eigen::Vector3d local = shapeToWorld_.linear().transpose() * direction;
  const double offset = direction.dot(shapeToWorld_.translation());
  const auto maxOver = [&](const std::vector<Eigen::Vector3d>& points) {
    double m = -std::numeric_limits<double>::infinity();
    for (const auto& p : points) m = std::max(m, local.dot(p));
    return m;
  };
  if (const auto* s = dynamic_cast<const geometry::Sphere*>(shape_.get()))
    return local.dot(s->centre()) + s->radius() * local.norm() + offset;
  if (const auto* p = dynamic_cast<const geometry::ConvexPolyhedron*>(shape_.get()))
    return maxOver(p->vertices()) + offset;
  if (const auto* c = dynamic_cast<const geometry::CompoundShape*>(shape_.get())) {
    double m = -std::numeric_limits<double>::infinity();
    for (const auto& part : c->parts()) m = std::max(m, maxOver(part.vertices()));
    return m + offset;
  }
  if (const auto* t = dynamic_cast<const geometry::TriangleMesh*>(shape_.get()))
    return maxOver(t->vertices()) + offset;
  const geometry::Aabb box = shape_->boundingBox();
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k)
    corners.emplace_back(k & 1 ? box.max.x() : box.min.x(), k & 2 ? box.max.y() : box.min.y(),
                         k & 4 ? box.max.z() : box.min.z());
  return maxOver(corners) + offset;
}

geometry::Aabb PlacedBody::worldBox() const
{
  geometry::Aabb b;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(a);
    b.max[a] = support(e);
    b.min[a] = -support(-e);
  }
  return b;
}

std::vector<geometry::ConvexPolyhedron> PlacedBody::worldConvexParts() const
{
  std::vector<geometry::ConvexPolyhedron> parts;
  if (const auto* p = dynamic_cast<const geometry::ConvexPolyhedron*>(shape_.get()))
    parts.push_back(p->transformed(shapeToWorld_));
  if (const auto* c = dynamic_cast<const geometry::CompoundShape*>(shape_.get()))
    for (const auto& part : c->parts()) parts.push_back(part.transformed(shapeToWorld_));
  return parts;
}

}  // namespace gcsph::solids
