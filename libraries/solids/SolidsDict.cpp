#include "solids/SolidsDict.hpp"
#include "solids/DictionaryLookup.hpp"

#include "core/Error.hpp"
#include "geometry/Sphere.hpp"
#include "solids/ContactDictionary.hpp"
#include "solids/PrescribedTable.hpp"
#include "solids/ShapeDictionary.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace gcsph::solids {

using detail::number;
using detail::scoped;
using detail::whereOf;

namespace {

Eigen::Vector3d vector3(const std::array<double, 3>& a)
{
  return {a[0], a[1], a[2]};
}

Eigen::Vector3d vectorOr(const core::Dictionary& d, const std::string& key, const Eigen::Vector3d& fallback)
{
  return vector3(d.getOrDefault<std::array<double, 3>>(key, {fallback.x(), fallback.y(), fallback.z()}));
}

// `orientation { axis (..); angle deg; }`: the rotation body -> world (SolidsDict.hpp).
Eigen::Quaterniond readOrientation(const core::Dictionary& body, const std::string& name)
{
  if (!body.found("orientation")) return Eigen::Quaterniond::Identity();
  const core::Dictionary& o = body.subDict("orientation");
  o.checkKeys({"axis", "angle"});
  const Eigen::Vector3d axis = vector3(o.get<std::array<double, 3>>("axis"));
  const double angle = o.get<double>("angle");
  if (!(axis.norm() > 0.0))
    throw core::FatalIOError(whereOf(o, "axis"), "body '" + name + "': the rotation axis must not be zero",
                             scoped(o, "axis"));
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle * std::numbers::pi / 180.0, axis.normalized())).normalized();
}

// planarMotion (n): a free body moving in the plane normal to n, turning about n only
// (PlanarConstraint.hpp); its initial velocity must lie in the plane and its angular velocity
// along n.
void readPlanarMotion(const core::Dictionary& d, const std::string& name, RigidBody& b)
{
  if (!d.found("planarMotion"))
    return;
  const Eigen::Vector3d n = vector3(d.get<std::array<double, 3>>("planarMotion"));
  const auto fail = [&](const std::string& what) {
    throw core::FatalIOError(whereOf(d, "planarMotion"), "body '" + name + "': " + what, scoped(d, "planarMotion"));
  };
  if (b.motion != BodyMotion::free)
    fail("planarMotion constrains a free body; this one is " + motionName(b.motion));
  if (!n.allFinite() || !(n.norm() > 0.0))
    fail("planarMotion must be a finite, non-zero normal of the plane the body moves in, e.g. (0 0 1)");
  b.planeNormal = n.normalized();
  const double scale = std::max(1.0, b.state.velocity.norm());
  if (std::abs(b.planeNormal.dot(b.state.velocity)) > 1e-12 * scale)
    fail("the initial velocity has a component along the planarMotion normal; give one in the plane");
  const Eigen::Vector3d w = b.state.angularVelocity;
  if ((w - b.planeNormal * b.planeNormal.dot(w)).norm() > 1e-12 * std::max(1.0, w.norm()))
    fail("the initial angular velocity is not along the planarMotion normal; a planar body turns about it only");
}

// motion, velocity and angularVelocity (SolidsDict.hpp, Motion).
void readMotion(const core::Dictionary& d, const std::string& name, RigidBody& b)
{
  const core::DictionaryEntry* motionEntry = d.findEntry("motion");
  const core::Dictionary* motionDict = motionEntry && motionEntry->isDict() ? &d.subDict("motion") : nullptr;
  std::string mode;
  if (motionDict) {
    mode = motionDict->getEnum("type", {"free", "fixed", "prescribed"});
    if (mode == "prescribed")
      motionDict->checkKeys({"type", "times", "velocity", "angularVelocity"});
    else
      motionDict->checkKeys({"type"});
  } else {
    mode = d.getEnumOrDefault("motion", {"free", "fixed", "prescribed"}, "free");
  }
  b.motion = motionFromName(mode);
  const bool table = motionDict && motionDict->found("times");
  if (table) {
    for (const char* key : {"velocity", "angularVelocity"})
      if (d.found(key))
        throw core::FatalIOError(whereOf(d, key),
                                 "body '" + name + "': a prescribed motion with a table takes the velocity and angular "
                                 "velocity from the table; remove " + std::string(key),
                                 scoped(d, key));
    b.prescribed = readPrescribedMotion(*motionDict, name);
    const PrescribedVelocity v0 = prescribedAt(b.prescribed, 0.0, name);
    b.state.velocity = v0.velocity;
    b.state.angularVelocity = v0.angularVelocity;
    return;
  }
  b.state.velocity = vectorOr(d, "velocity", Eigen::Vector3d::Zero());
  b.state.angularVelocity = vectorOr(d, "angularVelocity", Eigen::Vector3d::Zero());
  if (b.motion == BodyMotion::fixed) {
    for (const char* key : {"velocity", "angularVelocity"})
      if (d.found(key) && !vector3(d.get<std::array<double, 3>>(key)).isZero(0.0))
        throw core::FatalIOError(whereOf(d, key), "body '" + name + "': a fixed body cannot have a non-zero " + key,
                                 scoped(d, key));
  }
  if (b.motion == BodyMotion::prescribed)  // constant velocity: one row
    b.prescribed = PrescribedMotion{{0.0}, {b.state.velocity}, {b.state.angularVelocity}};
}

BodyDefinition readBody(const core::Dictionary& d, const std::string& name, const Eigen::Vector3d& gravity,
                        const core::Dictionary& top, const std::filesystem::path& caseRoot)
{
  d.checkKeys({"shape", "density", "position", "orientation", "velocity", "angularVelocity", "motion",
               "planarMotion", "characteristicLength", "projectedAreaDirection", "material"});
  BodyDefinition def;
  def.where = d.where();
  RigidBody& b = def.body;
  b.name = name;

  const ShapeDefinition shape = readShape(d.subDict("shape"), name, caseRoot);
  def.shapeType = shape.type;
  def.shape = shape.shape;

  b.density = d.get<double>("density");
  if (!(b.density > 0.0))
    throw core::FatalIOError(whereOf(d, "density"),
                             "body '" + name + "': density must be positive, got " + number(b.density),
                             scoped(d, "density"));
  const geometry::MassProperties mp = def.shape->massProperties();
  def.shapeCentre = mp.centre;
  b.volume = mp.volume;
  b.mass = b.density * mp.volume;
  b.inertiaBody = b.density * mp.inertia;

  def.material = d.getOrDefault("material", defaultBodyMaterial);
  if (def.material == wallMaterial)
    throw core::FatalIOError(whereOf(d, "material"),
                             "body '" + name + "': the material '" + std::string(wallMaterial) +
                                 "' is the domain's walls'; give the body another name for its material",
                             scoped(d, "material"));

  b.state.position = vector3(d.get<std::array<double, 3>>("position"));
  b.state.orientation = readOrientation(d, name);
  readMotion(d, name, b);
  readPlanarMotion(d, name, b);

  // A_p along gravity (or the given direction), the body in its initial orientation: the
  // direction in the body frame is q^-1 d.
  Eigen::Vector3d direction = gravity;
  core::SourceLocation directionAt = whereOf(top, "gravity");
  if (d.found("projectedAreaDirection")) {
    direction = vector3(d.get<std::array<double, 3>>("projectedAreaDirection"));
    directionAt = whereOf(d, "projectedAreaDirection");
    if (!(direction.norm() > 0.0))
      throw core::FatalIOError(directionAt, "body '" + name + "': projectedAreaDirection must not be zero",
                               scoped(d, "projectedAreaDirection"));
  } else if (!(gravity.norm() > 0.0)) {
    throw core::FatalIOError(d.where(),
                             "body '" + name + "': gravity is zero, so give projectedAreaDirection (the direction of "
                             "the projected area A_p of (36))",
                             d.scope());
  }
  def.projectedArea = def.shape->projectedArea(b.state.orientation.conjugate() * direction);

  if (d.found("characteristicLength")) {
    def.characteristicLength = d.get<double>("characteristicLength");
    if (!(def.characteristicLength > 0.0))
      throw core::FatalIOError(whereOf(d, "characteristicLength"),
                               "body '" + name + "': characteristicLength must be positive, got " +
                                   number(def.characteristicLength),
                               scoped(d, "characteristicLength"));
  } else if (const auto* sphere = dynamic_cast<const geometry::Sphere*>(def.shape.get())) {
    def.characteristicLength = 2.0 * sphere->radius();
  } else {
    def.characteristicLength = std::sqrt(4.0 * def.projectedArea / std::numbers::pi);
  }
  return def;
}

}  // namespace

std::filesystem::path solidsDictPath(const core::CaseDirectory& caseDir)
{
  return caseDir.constantPath("solidsDict");
}

SolidsDict readSolidsDict(const core::CaseDirectory& caseDir)
{
  const std::filesystem::path file = solidsDictPath(caseDir);
  if (!std::filesystem::is_regular_file(file))
    throw core::Error("cannot read " + file.string() + ": no such file (the case's bodies are described there)");
  return readSolidsDict(core::Dictionary::read(file), caseDir.root());
}

SolidsDict readSolidsDict(const core::Dictionary& dict, const std::filesystem::path& caseRoot)
{
  dict.checkKeys({"gravity", "bodies", "contact"});
  SolidsDict s;
  s.file = dict.fileName();
  s.gravity = vector3(dict.get<std::array<double, 3>>("gravity"));
  const core::Dictionary& bodies = dict.subDict("bodies");
  for (const std::string& name : bodies.keys()) {
    if (!bodies.isDict(name))
      throw core::FatalIOError(bodies.findEntry(name)->where,
                               "body '" + name + "' must be a dictionary { shape {...}; density ...; position (...); }",
                               scoped(bodies, name));
    s.bodies.push_back(readBody(bodies.subDict(name), name, s.gravity, dict, caseRoot));
  }
  if (s.bodies.empty())
    throw core::FatalIOError(bodies.where(), "no body: give at least one, e.g. sphere { shape { type sphere; radius "
                                             "1e-3; } density 1250; position (0 0 0); }",
                             "bodies");
  if (dict.found("contact")) {
    std::vector<std::string> materials;
    for (const auto& b : s.bodies) materials.push_back(b.material);
    s.contact = readContactSettings(dict.subDict("contact"), materials);
  }
  s.settings = dict.settingsUsed();
  return s;
}

}  // namespace gcsph::solids
