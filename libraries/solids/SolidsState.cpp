#include "solids/SolidsState.hpp"
#include "solids/DictionaryLookup.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "solids/PlanarConstraint.hpp"
#include "solids/PrescribedTable.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

namespace gcsph::solids {

using detail::scoped;
using detail::whereOf;

namespace {

constexpr double massTolerance = 1e-12;      // relative: mass = density * volume
constexpr double symmetryTolerance = 1e-12;  // relative to the largest inertia entry
constexpr double unitTolerance = 1e-9;       // | |q| - 1 | beyond this is an error
constexpr double roundOffTolerance = 1e-15;  // below this q is kept as written (bitwise restarts)

// The eight load vectors in file order.
struct LoadField {
  const char* key;
  Eigen::Vector3d BodyLoads::*member;
};
constexpr LoadField loadFields[] = {
    {"pressureForce", &BodyLoads::pressureForce},   {"viscousForce", &BodyLoads::viscousForce},
    {"contactForce", &BodyLoads::contactForce},     {"gravityForce", &BodyLoads::gravityForce},
    {"pressureMoment", &BodyLoads::pressureMoment}, {"viscousMoment", &BodyLoads::viscousMoment},
    {"contactMoment", &BodyLoads::contactMoment},
};

std::string number(double v)
{
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// --- writing ---

core::DictionaryItem item(double v, const std::string& body, const char* key)
{
  if (!std::isfinite(v))
    throw core::Error("cannot write the solids state: body '" + body + "' has the non-finite " + key + " " + number(v));
  return core::DictionaryItem::makeNumber(v);
}

std::vector<core::DictionaryItem> items(std::initializer_list<double> values, const std::string& body, const char* key)
{
  std::vector<core::DictionaryItem> list;
  for (double v : values) list.push_back(item(v, body, key));
  return {core::DictionaryItem::makeList(std::move(list))};
}

std::vector<core::DictionaryItem> items(const Eigen::Vector3d& v, const std::string& body, const char* key)
{
  return items({v.x(), v.y(), v.z()}, body, key);
}

// --- reading ---

[[noreturn]] void fail(const core::Dictionary& d, const std::string& key, const std::string& body,
                       const std::string& message)
{
  throw core::FatalIOError(whereOf(d, key), "body '" + body + "': " + message, scoped(d, key));
}

double positive(const core::Dictionary& d, const std::string& key, const std::string& body)
{
  const double v = d.get<double>(key);
  if (!(v > 0.0)) fail(d, key, body, key + " must be positive, got " + number(v));
  return v;
}

Eigen::Vector3d vector3(const core::Dictionary& d, const std::string& key)
{
  const auto a = d.get<std::array<double, 3>>(key);
  return {a[0], a[1], a[2]};
}

std::vector<double> numbers(const core::Dictionary& d, const std::string& key, std::size_t n, const std::string& body)
{
  const auto v = d.get<std::vector<double>>(key);
  if (v.size() != n)
    fail(d, key, body, key + " needs " + std::to_string(n) + " numbers, found " + std::to_string(v.size()));
  return v;
}

Eigen::Quaterniond unitQuaternion(const core::Dictionary& d, const std::string& body)
{
  const std::vector<double> w = numbers(d, "orientation", 4, body);
  Eigen::Quaterniond q(w[0], w[1], w[2], w[3]);
  const double norm = q.norm();
  if (!(std::abs(norm - 1.0) <= unitTolerance))
    fail(d, "orientation", body,
         "the orientation (w x y z) must be a unit quaternion, its norm is " + number(norm) + " (off 1 by more than " +
             number(unitTolerance) + ")");
  if (std::abs(norm - 1.0) > roundOffTolerance) q.normalize();
  return q;
}

Eigen::Matrix3d inertia(const core::Dictionary& d, const std::string& body)
{
  const std::vector<double> v = numbers(d, "inertia", 9, body);
  Eigen::Matrix3d I;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) I(r, c) = v[std::size_t(3 * r + c)];
  const double scale = I.cwiseAbs().maxCoeff();
  if (!((I - I.transpose()).cwiseAbs().maxCoeff() <= symmetryTolerance * scale))
    fail(d, "inertia", body, "the inertia tensor (Ixx Ixy Ixz Iyx Iyy Iyz Izx Izy Izz) must be symmetric");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(I);
  const double smallest = eigen.eigenvalues().minCoeff();
  if (!(smallest > 0.0))
    fail(d, "inertia", body,
         "the inertia tensor must be positive definite, its smallest principal moment is " + number(smallest));
  return I;
}

BodyRecord readBody(const core::Dictionary& d, const std::string& name)
{
  std::vector<std::string> allowed{"motion",          "density",      "volume",        "mass",
                                   "inertia",         "position",     "orientation",   "velocity",
                                   "angularVelocity", "projectedArea", "characteristicLength", "prescribedMotion",
                                   "planarMotion"};
  for (const LoadField& f : loadFields) allowed.push_back(f.key);
  d.checkKeys(allowed);

  BodyRecord r;
  RigidBody& b = r.body;
  b.name = name;
  b.motion = motionFromName(d.getEnum("motion", {"free", "fixed", "prescribed"}));
  b.density = positive(d, "density", name);
  b.volume = positive(d, "volume", name);
  b.mass = positive(d, "mass", name);
  if (!(std::abs(b.mass - b.density * b.volume) <= massTolerance * b.mass))
    fail(d, "mass", name,
         "mass " + number(b.mass) + " is not density * volume = " + number(b.density * b.volume) + " (relative " +
             number(massTolerance) + ")");
  b.inertiaBody = inertia(d, name);
  b.state.position = vector3(d, "position");
  b.state.orientation = unitQuaternion(d, name);
  b.state.velocity = vector3(d, "velocity");
  b.state.angularVelocity = vector3(d, "angularVelocity");
  r.projectedArea = positive(d, "projectedArea", name);
  r.characteristicLength = positive(d, "characteristicLength", name);
  for (const LoadField& f : loadFields) r.loads.*f.member = vector3(d, f.key);

  const bool table = d.found("prescribedMotion");
  if (b.motion == BodyMotion::prescribed && !table)
    fail(d, "motion", name, "a prescribed body needs its prescribedMotion table");
  if (b.motion != BodyMotion::prescribed && table)
    fail(d, "prescribedMotion", name, "only a prescribed body has a prescribedMotion table (motion is " +
                                          motionName(b.motion) + ")");
  if (table) {
    const core::Dictionary& m = d.subDict("prescribedMotion");
    m.checkKeys({"times", "velocity", "angularVelocity"});
    b.prescribed = readPrescribedMotion(m, name);
  }
  if (d.found("planarMotion")) { // the plane's unit normal (PlanarConstraint.hpp)
    const Eigen::Vector3d n = vector3(d, "planarMotion");
    if (b.motion != BodyMotion::free)
      fail(d, "planarMotion", name, "only a free body has a planarMotion (motion is " + motionName(b.motion) + ")");
    if (!(std::abs(n.norm() - 1.0) <= unitTolerance))
      fail(d, "planarMotion", name, "the planarMotion normal must be a unit vector, its norm is " + number(n.norm()));
    b.planeNormal = n.normalized();
  }
  return r;
}

}  // namespace

std::filesystem::path solidsStatePath(const std::filesystem::path& timeDir)
{
  return timeDir / "solids";
}

void writeSolidsState(const std::filesystem::path& file, const std::vector<BodyRecord>& bodies,
                      std::string_view timeName)
{
  core::Dictionary out;
  detail::addFoamHeader(out, "solids", timeName);

  core::Dictionary& all = out.addSubDict("bodies");
  for (const BodyRecord& r : bodies) {
    const RigidBody& b = r.body;
    const std::string& n = b.name;
    if (!core::isWord(n) || n.find('/') != std::string::npos)
      throw core::Error("cannot write the solids state: the body name '" + n + "' is not a dictionary keyword");
    if (all.found(n)) throw core::Error("cannot write the solids state: two bodies are named '" + n + "'");
    core::Dictionary& d = all.addSubDict(n);
    d.set<std::string>("motion", motionName(b.motion));
    d.setItems("density", {item(b.density, n, "density")});
    d.setItems("volume", {item(b.volume, n, "volume")});
    d.setItems("mass", {item(b.mass, n, "mass")});
    const Eigen::Matrix3d& I = b.inertiaBody;
    d.setItems("inertia", items({I(0, 0), I(0, 1), I(0, 2), I(1, 0), I(1, 1), I(1, 2), I(2, 0), I(2, 1), I(2, 2)}, n,
                                "inertia"));
    d.setItems("position", items(b.state.position, n, "position"));
    const Eigen::Quaterniond& q = b.state.orientation;
    d.setItems("orientation", items({q.w(), q.x(), q.y(), q.z()}, n, "orientation"));
    d.setItems("velocity", items(b.state.velocity, n, "velocity"));
    d.setItems("angularVelocity", items(b.state.angularVelocity, n, "angularVelocity"));
    d.setItems("projectedArea", {item(r.projectedArea, n, "projectedArea")});
    d.setItems("characteristicLength", {item(r.characteristicLength, n, "characteristicLength")});
    for (const LoadField& f : loadFields) d.setItems(f.key, items(r.loads.*f.member, n, f.key));
    if (b.motion == BodyMotion::prescribed) writePrescribedMotion(d.addSubDict("prescribedMotion"), b.prescribed, n);
    if (isPlanar(b.planeNormal)) d.setItems("planarMotion", items(b.planeNormal, n, "planarMotion"));
  }
  out.write(file);
}

std::vector<BodyRecord> readSolidsState(const std::filesystem::path& file)
{
  if (!std::filesystem::is_regular_file(file))
    throw core::Error("cannot read the solids state " + file.string() + ": no such file");
  const core::Dictionary dict = core::Dictionary::read(file);
  dict.checkKeys({"bodies"});
  const core::Dictionary& bodies = dict.subDict("bodies");
  std::vector<BodyRecord> out;
  for (const std::string& name : bodies.keys()) {
    if (!bodies.isDict(name))
      throw core::FatalIOError(bodies.findEntry(name)->where, "body '" + name + "' must be a dictionary",
                               scoped(bodies, name));
    out.push_back(readBody(bodies.subDict(name), name));
  }
  if (out.empty()) throw core::FatalIOError(bodies.where(), "no body in the solids state", "bodies");
  return out;
}

}  // namespace gcsph::solids
