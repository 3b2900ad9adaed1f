#pragma once
// The rigid-body shapes of the solids (NUMERICS.md 2.6): one interface for the analytic
// sphere, convex polyhedra, compounds of convex polyhedra and closed triangle meshes
// (TriangleMesh.hpp, read from STL/OBJ by TriangleMeshReader.hpp), and for the analytic
// shapes (ellipsoid, capsule) still to come.
//
// Why a virtual interface and not a std::variant: the set of shapes is open (STL meshes
// through assimp, more analytic shapes) and each new one should be one new class, not an
// edit of every visit; the queries run on the host at set-up (sampling, mass properties,
// the fluid carve-out), where a virtual call per query costs nothing next to the query.
// Particle kernels never see a Shape: they get the sampled particles, and contact gets
// its own device representation.
//
// Coordinates are the shape's own (its body frame as built); placing and moving bodies is
// the solids library's business. Host geometry uses Eigen (ARCHITECTURE.md); only the
// sampled particles use Vec3 (SurfaceSamples.hpp).
#include "geometry/Aabb.hpp"
#include "geometry/MassProperties.hpp"
#include "geometry/SurfacePoint.hpp"
#include "geometry/SurfaceSamples.hpp"

#include <Eigen/Core>
#include <string>

namespace gcsph::geometry {

class Shape {
public:
  virtual ~Shape() = default;

  // What the shape is, for messages ("sphere", "convex polyhedron 'cuboid'", ...).
  virtual std::string describe() const = 0;
  // True for points of the solid; points within round-off of the surface may go either way.
  virtual bool inside(const Eigen::Vector3d& x) const = 0;
  // The nearest surface point, the outward normal there and the signed distance.
  virtual SurfacePoint closestSurfacePoint(const Eigen::Vector3d& x) const = 0;
  // Signed distance to the surface, negative inside.
  virtual double signedDistance(const Eigen::Vector3d& x) const { return closestSurfacePoint(x).signedDistance; }
  // Volume, centre of mass and inertia about it, exact, for unit density.
  virtual MassProperties massProperties() const = 0;
  // Area of the shadow on a plane normal to `direction` (the A_p of the drag coefficient
  // (36)). The direction need not be unit; zero or non-finite throws core::Error.
  virtual double projectedArea(const Eigen::Vector3d& direction) const = 0;
  virtual Aabb boundingBox() const = 0;
  // The exact area of the surface that sampleSurface covers (the outer surface).
  virtual double surfaceArea() const = 0;
  // Particles on the surface spaced about delta0, each with its outward unit normal and
  // the area it stands for; the areas add up to surfaceArea() (NUMERICS.md 2.6 asks 1 %;
  // every shape here tiles its surface exactly). delta0 <= 0 throws core::Error.
  virtual SurfaceSamples sampleSurface(double delta0) const = 0;
};

// delta0 checked for sampling a surface of the given area: positive, finite, and not so
// small that the shape would get more than 1e8 particles (a units mistake). Throws
// core::Error naming the shape otherwise.
void checkSamplingSpacing(double delta0, double area, const std::string& what);

// The unit vector along `direction`; throws core::Error naming `what` if it is zero or
// not finite.
Eigen::Vector3d unitDirection(const Eigen::Vector3d& direction, const std::string& what);

}  // namespace gcsph::geometry
