#pragma once
// The case's rigid bodies as constant/solidsDict describes them (DESIGN.md, Case directory;
// NUMERICS.md "Solids (2.6)"): what gcsphMeshSolids samples, gcsphFillFluid carves out
// and the solver starts from.
//
//   gravity (0 -9.81 0);                 // required: (28), and the projected-area direction
//   bodies
//   {
//       sphere                           // the body's name: bodyId = its index in this list
//       {
//           shape       { type sphere; radius 1.25e-3; }
//           density     1250;            // kg/m^3, > 0
//           position    (7.5e-3 40e-3 7.5e-3);   // world position of the centre of mass
//           orientation { axis (0 0 1); angle 30; }  // optional, default none (see below)
//           velocity    (0 0 0);         // optional, world frame, m/s
//           angularVelocity (0 0 0);     // optional, world frame, rad/s
//           motion      free;            // optional: free (default) | fixed | prescribed
//           planarMotion (0 0 1);        // optional, free bodies: moves in the plane normal
//                                        // to it and turns about it only (below)
//           characteristicLength 2.5e-3; // optional (see below)
//           projectedAreaDirection (0 -1 0);  // optional, default: along gravity
//           material    glass;           // optional, default solid: its contact parameters
//       }
//   }
//   contact { default { restitution 0.9; contactTime 1e-4; friction 0.3; } }
//                                        // optional: DEM contact (ContactDictionary.hpp);
//                                        // without it contact is off
//
// Shapes (`shape { type ...; }`, geometry/PolyhedronBuilders.hpp, CompoundBuilders.hpp):
//   sphere            radius r
//   cuboid            size (a b c)                         edges along x, y, z
//   prism             sides n; radius r; length l; axis (0 0 1)   regular n-gon prism,
//                     r the circumradius, first vertex on e1 of the axis (axis optional)
//   trapezoidalPrism  bottomWidth; topWidth; height; length
//   ring              innerRadius; outerRadius; height; segments 12   (segments optional)
//   cross             base; width; height
//   mesh              file "constant/triSurface/x.stl"; scale 1   (a relative file is
//                     taken from the case folder; scale optional; needs assimp)
//
// Frames. The body frame has the shape's axes and its origin at the shape's centre of
// mass c (exact, geometry::MassProperties): a point X_s of the shape is X = X_s - c in
// the body frame and x = position + q X in the world (RigidBody.hpp).
//
// Orientation convention: `orientation { axis (ax ay az); angle theta; }` is the
// right-handed rotation by theta DEGREES about the world axis through the centre of mass
// that takes the body frame (as built) to its place in the world; absent, the body
// frame is the world's. In time folders (SolidsState.hpp) the orientation is the unit
// quaternion (w x y z) of that rotation.
//
// Motion: `motion free;` (34)-(35); `motion fixed;` (velocity and angularVelocity must be
// zero or absent); `motion prescribed;` moves with the constant velocity and
// angularVelocity given; a table, piecewise linear in time (RigidBody.hpp, prescribedAt;
// columns: PrescribedTable.hpp),
//     motion
//     {
//         type            prescribed;
//         times           (0 0.5 1);
//         velocity        ((0 0 0) (0 -0.01 0) (0 -0.01 0));
//         angularVelocity ((0 0 0) (0 0 0) (0 0 0));
//     }
// moves with it, its value at t = 0 being the initial velocity (the body's velocity and
// angularVelocity are then not given). `planarMotion (nx ny nz);` constrains a free body to
// the plane normal to n (the loads' components along n and the moments about the plane's
// axes are taken by the constraint, PlanarConstraint.hpp): the 2-D motion of a body that
// spans a slab between symmetry planes; its initial velocity must lie in the plane and its
// angular velocity along n (errors otherwise, as for a fixed or prescribed body with it).
//
// Characteristic length (the Re of the drag coefficient (36)): the sphere's diameter; for
// the other shapes the diameter of the sphere of equal projected area, sqrt(4 A_p / pi),
// unless `characteristicLength` is given. A_p is the projected area along gravity (or
// projectedAreaDirection; required when gravity is zero), with the body in its initial
// orientation.
//
// Errors are core::FatalIOError naming solidsDict's file and line and the body: unknown
// keys (with a did-you-mean hint), missing keys, wrong types, non-finite values (the
// dictionary reader rejects nan and inf), a non-positive density or dimension, a zero
// rotation axis, an inconsistent motion, no body; a body named twice is the reader's
// duplicate-entry error.
#include "core/CaseDirectory.hpp"
#include "core/Dictionary.hpp"
#include "geometry/Shape.hpp"
#include "solids/ContactSettings.hpp"
#include "solids/RigidBody.hpp"
#include "solids/SolidsState.hpp"

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace gcsph::solids {

struct BodyDefinition {
  RigidBody body;                                // name, motion, mass properties, initial state
  std::string shapeType;                         // "sphere", "cuboid", ... as in solidsDict
  std::shared_ptr<const geometry::Shape> shape;  // in shape coordinates
  Eigen::Vector3d shapeCentre = Eigen::Vector3d::Zero();  // centre of mass, shape coordinates
  double projectedArea = 0.0;                    // A_p of (36), m^2
  double characteristicLength = 0.0;             // m
  std::string material = defaultBodyMaterial;    // its contact parameters (ContactSettings.hpp)
  core::SourceLocation where;                    // the body's entry in solidsDict

  // The body at time 0 for <time>/solids: zero loads.
  BodyRecord record() const { return BodyRecord{body, BodyLoads{}, projectedArea, characteristicLength}; }
};

struct SolidsDict {
  std::string file;                                 // as read, for messages
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // m/s^2
  std::vector<BodyDefinition> bodies;               // bodyId = index
  ContactSettings contact;                          // the `contact` block; enabled false without
  std::vector<core::SettingUsed> settings;          // every setting read, defaults included
};

// <case>/constant/solidsDict.
std::filesystem::path solidsDictPath(const core::CaseDirectory& caseDir);

// Reads <case>/constant/solidsDict (core::Error when the file is missing).
SolidsDict readSolidsDict(const core::CaseDirectory& caseDir);
// The same from a dictionary already read; relative mesh files are taken from caseRoot.
SolidsDict readSolidsDict(const core::Dictionary& dict, const std::filesystem::path& caseRoot);

}  // namespace gcsph::solids
