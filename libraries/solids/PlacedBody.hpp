#pragma once
// A body's shape at its pose in the world (RigidBody.hpp, Frames): x = position + q X with
// X = X_s - c, X_s the shape's own coordinates and c its centre of mass. World-frame
// queries for the set-up tools: signed distance (the fluid carve-out), extent (the domain
// check), and the shape transformed for the overlap checks. Host geometry, Eigen.
#include "geometry/Aabb.hpp"
#include "geometry/ConvexPolyhedron.hpp"
#include "geometry/Shape.hpp"
#include "solids/RigidBody.hpp"

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace gcsph::solids {

struct BodyDefinition;

class PlacedBody {
public:
  PlacedBody(std::shared_ptr<const geometry::Shape> shape, const Eigen::Vector3d& shapeCentre,
             const RigidBodyState& state);
  // The body of a definition at its initial state.
  explicit PlacedBody(const BodyDefinition& definition);

  const geometry::Shape& shape() const { return *shape_; }
  // Shape coordinates -> world, and back.
  const Eigen::Isometry3d& shapeToWorld() const { return shapeToWorld_; }
  Eigen::Vector3d toWorld(const Eigen::Vector3d& shapePoint) const { return shapeToWorld_ * shapePoint; }
  Eigen::Vector3d toShape(const Eigen::Vector3d& world) const { return worldToShape_ * world; }
  // Body frame (origin at the centre of mass) <-> shape coordinates.
  Eigen::Vector3d bodyFromShape(const Eigen::Vector3d& shapePoint) const { return shapePoint - centre_; }

  // Signed distance of a world point to the surface, negative inside.
  double signedDistance(const Eigen::Vector3d& world) const { return shape_->signedDistance(toShape(world)); }
  // max over the solid of d . x (the support function), world frame: exact for spheres,
  // convex polyhedra, compounds and triangle meshes (their vertices), the rotated
  // bounding box of the shape (an upper bound) for any other shape.
  double support(const Eigen::Vector3d& direction) const;
  // The world bounding box from the support function along the axes.
  geometry::Aabb worldBox() const;
  // The convex parts of a polyhedron or compound, in world coordinates; empty for a shape
  // that is not made of convex polyhedra (sphere, mesh).
  std::vector<geometry::ConvexPolyhedron> worldConvexParts() const;

private:
  std::shared_ptr<const geometry::Shape> shape_;
  Eigen::Vector3d centre_;
  Eigen::Isometry3d shapeToWorld_;
  Eigen::Isometry3d worldToShape_;
};

}  // namespace gcsph::solids
