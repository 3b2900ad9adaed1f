#include "solids/DemStepper.hpp"

#include "core/Error.hpp"
#include "solids/ContactDetection.hpp"
#include "solids/ContactLaw.hpp"
#include "solids/DictionaryLookup.hpp"
#include "solids/PlanarConstraint.hpp"
#include "solids/RigidBodyMotion.hpp"
#include "solids/SolidsDict.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace gcsph::solids {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

bool movesByContact(const DemBody& b)
{
  return b.motion == BodyMotion::free;
}

double contactMass(const DemBody& b)
{
  return movesByContact(b) ? b.mass : infinity;
}

// The lowest value of n . x over the box.
double lowestAlong(const geometry::Aabb& box, const Eigen::Vector3d& n)
{
  double s = 0.0;
  for (int k = 0; k < 3; ++k)
    s += std::min(n[k] * box.min[k], n[k] * box.max[k]);
  return s;
}

} // namespace

DemScene demScene(const SolidsDict& solids, const geometry::BoxDomain& domain)
{
  if (!solids.contact.enabled)
    throw core::Error(solids.file + ": no contact block, so a DEM scene has no contact law; add contact { default { "
                                    "restitution 0.9; contactTime 1e-4; friction 0.3; } }");
  DemScene scene;
  scene.contact = solids.contact;
  scene.gravity = solids.gravity;
  scene.walls = contactWalls(domain);
  for (const BodyDefinition& def : solids.bodies) {
    DemBody b;
    b.name = def.body.name;
    b.motion = def.body.motion;
    b.prescribed = def.body.prescribed;
    b.mass = def.body.mass;
    b.inertiaBody = def.body.inertiaBody;
    b.planeNormal = def.body.planeNormal;
    const double spacing = solids.contact.meshSphereSpacing > 0.0 ? solids.contact.meshSphereSpacing
                                                                  : defaultMeshSphereSpacing(def.shape->boundingBox());
    b.shape = std::make_shared<const ContactShape>(ContactShape::fromShape(*def.shape, def.shapeCentre, spacing));
    b.material = solids.contact.material(def.material);
    scene.bodies.push_back(std::move(b));
  }
  return scene;
}

void adoptBodies(DemScene& scene, const std::vector<RigidBody>& bodies)
{
  const auto fail = [](const std::string& what) {
    throw core::Error("the contact scene's bodies are not the time folder's (" + what +
                      "): constant/solidsDict changed after gcsphMeshSolids; run gcsphMeshSolids -overwrite and "
                      "gcsphFillFluid -overwrite again");
  };
  if (scene.bodies.size() != bodies.size())
    fail(std::to_string(scene.bodies.size()) + " bodies for " + std::to_string(bodies.size()));
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    DemBody& d = scene.bodies[b];
    const RigidBody& r = bodies[b];
    if (d.name != r.name)
      fail("body " + std::to_string(b) + " is '" + d.name + "' there and '" + r.name + "' here");
    if (d.motion != r.motion)
      fail("body '" + r.name + "' moves " + motionName(d.motion) + " there and " + motionName(r.motion) + " here");
    if (r.motion == BodyMotion::free && std::abs(d.mass - r.mass) > 1e-9 * r.mass)
      fail("body '" + r.name + "' has mass " + std::to_string(d.mass) + " kg there and " + std::to_string(r.mass) +
           " kg here");
    d.mass = r.mass;
    d.inertiaBody = r.inertiaBody;
    d.planeNormal = r.planeNormal;
    d.prescribed = r.prescribed;
  }
}


// dW/dt (body frame) of body i at orientation R and body-frame W under the world moment M:
// (35), or for a planar body its rate about the plane's normal (PlanarConstraint.hpp).
Eigen::Vector3d DemStepper::angularRate(std::size_t i, const Eigen::Matrix3d& R, const Eigen::Vector3d& W,
                                        const Eigen::Vector3d& M) const
{
  const DemBody& b = scene_.bodies[i];
  if (isPlanar(b.planeNormal))
    return R.transpose() * planarAngularAcceleration(b.planeNormal, R, b.inertiaBody, M);
  return inertiaInverse_[i] * (R.transpose() * M - W.cross(b.inertiaBody * W));
}

DemStepper::DemStepper(DemScene scene) : scene_(std::move(scene))
{
  const std::size_t n = scene_.bodies.size();
  const bool contact = scene_.contact.enabled;
  if (contact)
    wallMaterial_ = scene_.contact.material(wallMaterial);
  const int materials = static_cast<int>(scene_.contact.materials.size());
  inertiaInverse_.resize(n, Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const DemBody& b = scene_.bodies[i];
    const std::string who = "DEM body '" + b.name + "': ";
    if (!b.shape)
      throw core::Error(who + "has no contact shape");
    if (contact && (b.material < 0 || b.material >= materials))
      throw core::Error(who + "material id " + std::to_string(b.material) + " is not one of the " +
                        std::to_string(materials) + " materials of the contact settings");
    if (b.motion != BodyMotion::free)
      continue;
    if (!(b.mass > 0.0) || !std::isfinite(b.mass))
      throw core::Error(who + "a free body needs a positive finite mass, got " + detail::number(b.mass));
    const Eigen::LLT<Eigen::Matrix3d> llt(b.inertiaBody);
    if (!b.inertiaBody.isApprox(b.inertiaBody.transpose(), 1e-12) || llt.info() != Eigen::Success ||
        !b.inertiaBody.allFinite())
      throw core::Error(who + "the inertia tensor is not symmetric positive definite");
    inertiaInverse_[i] = b.inertiaBody.inverse();
  }
  // Hertz: R per body (a sphere's radius, else the bounding radius) and alpha per pair.
  hertzRadius_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    hertzRadius_[i] = scene_.bodies[i].shape->kind() == ContactShapeKind::sphere ? scene_.bodies[i].shape->radius()
                                                                                 : scene_.bodies[i].shape->boundingRadius();
  hertzAlpha_.assign(scene_.contact.table.size(), 0.0);
  for (std::size_t k = 0; k < scene_.contact.table.size(); ++k)
    if (contact && scene_.contact.table[k].hertz)
      hertzAlpha_[k] = hertzDampingRatio(scene_.contact.table[k].restitution);
  // Per material: the lightest and the smallest body that moves by contact (the shortest
  // Hertz contact time of the material's pairs is theirs: t_c grows with m* and R*).
  std::vector<double> lightest(materials, infinity), smallest(materials, infinity);
  for (std::size_t i = 0; i < n && contact; ++i)
    if (movesByContact(scene_.bodies[i])) {
      lightest[scene_.bodies[i].material] = std::min(lightest[scene_.bodies[i].material], scene_.bodies[i].mass);
      smallest[scene_.bodies[i].material] = std::min(smallest[scene_.bodies[i].material], hertzRadius_[i]);
    }
  // The longest sub-step: the shortest contact time among the pairs of materials that can
  // meet (two bodies of which one moves by contact, or such a body and a wall).
  substep_ = infinity;
  if (contact) {
    const auto consider = [&](int a, int b) {
      const ContactParameters& p = scene_.contact.parameters(a, b);
      double tc = p.contactTime;
      if (p.hertz) {
        // b the moving body's material; a a wall's (or another body's: the lightest of each).
        const bool wall = a == wallMaterial_;
        const double m = wall ? lightest[b] : effectiveMass(lightest[a], lightest[b]);
        const double R = wall ? smallest[b] : smallest[a] * smallest[b] / (smallest[a] + smallest[b]);
        if (!std::isfinite(m) || !std::isfinite(R))
          return; // no such body moves by contact
        tc = hertzContactTime(hertzEffectiveModulus(p.youngsModulus, p.poissonRatio), R, m, p.impactSpeed);
      }
      substep_ = std::min(substep_, tc / scene_.contact.substepsPerContactTime);
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (!movesByContact(scene_.bodies[i]))
        continue;
      if (!scene_.walls.empty())
        consider(wallMaterial_, scene_.bodies[i].material);
      for (std::size_t j = 0; j < n; ++j)
        if (j != i)
          consider(scene_.bodies[i].material, scene_.bodies[j].material);
    }
  }
  // The broad phase's skin: a tenth of the median body's bounding radius.
  std::vector<double> radii;
  for (const auto& b : scene_.bodies)
    radii.push_back(b.shape->boundingRadius());
  if (!radii.empty()) {
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    skin_ = 0.1 * radii[radii.size() / 2];
  }
  builtPosition_.resize(n);
  builtMargin_.resize(n);
  builtOrientation_.resize(n);
  posed_.resize(n);
  velocity_.resize(n);
  angularVelocity_.resize(n);
  margin_.resize(n);
  boxes_.resize(n);
}

NormalLaw DemStepper::normalLaw(int first, int second) const
{
  const bool wall = first < 0;
  const DemBody& b = scene_.bodies[second];
  const int materialA = wall ? wallMaterial_ : scene_.bodies[first].material;
  const ContactParameters& p = scene_.contact.parameters(materialA, b.material);
  const double m = effectiveMass(wall ? infinity : contactMass(scene_.bodies[first]), contactMass(b));
  if (!p.hertz)
    return linearSpringDashpot(p.restitution, p.contactTime, m);
  const double rb = hertzRadius_[second];
  const double R = wall ? rb : hertzRadius_[first] * rb / (hertzRadius_[first] + rb);
  return hertzSpringDashpot(hertzAlpha_[materialA * scene_.contact.materials.size() + b.material],
                            hertzEffectiveModulus(p.youngsModulus, p.poissonRatio), R, m);
}

DemState DemStepper::start(std::vector<RigidBodyState> bodies, double time)
{
  if (bodies.size() != scene_.bodies.size())
    throw core::Error("DEM: " + std::to_string(bodies.size()) + " body states given for " +
                      std::to_string(scene_.bodies.size()) + " bodies");
  DemState state;
  state.time = time;
  state.bodies = std::move(bodies);
  state.previousSubstep = 0.0;
  for (std::size_t i = 0; i < state.bodies.size(); ++i) {
    velocity_[i] = state.bodies[i].velocity;
    angularVelocity_[i] = state.bodies[i].angularVelocity;
  }
  const double h = std::isfinite(substep_) ? substep_ : 1.0;
  evaluate(state, h, false);
  state.previousContact = state.contact;
  return state;
}

void DemStepper::evaluate(DemState& state, double h, bool accumulate)
{
  const std::size_t n = scene_.bodies.size();
  state.contact.assign(n, DemLoad{});
  state.contacts.clear();
  if (!scene_.contact.enabled) {
    state.history.clear();
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const RigidBodyState& s = state.bodies[i];
    posed_[i].pose(*scene_.bodies[i].shape, s.position, s.orientation);
    // How far the body's points can move in half a sub-step: the gap a touch beginning
    // inside the sub-step can close (ContactLaw.hpp, Sub-steps).
    const double speed = velocity_[i].norm() + angularVelocity_[i].norm() * scene_.bodies[i].shape->boundingRadius();
    margin_[i] = 0.5 * h * speed;
  }
  // The broad phase's pairs hold, for this state or any other, while no body is further
  // from where it was when they were found than half the skin, plus its margin then, less
  // its margin now (a point of a body moves at most |dx| + R |dtheta|): they were found
  // with every box widened by half the skin and its margin.
  bool rebuild = !builtOnce_;
  for (std::size_t i = 0; i < n && !rebuild; ++i) {
    const RigidBodyState& s = state.bodies[i];
    // The turn's angle theta = 2 asin(|vec(q_built^-1 q)|) <= pi |vec(...)|.
    const double turn = std::numbers::pi * (builtOrientation_[i].conjugate() * s.orientation).vec().norm();
    const double moved = (s.position - builtPosition_[i]).norm() + scene_.bodies[i].shape->boundingRadius() * turn;
    rebuild = moved + margin_[i] > 0.5 * skin_ + builtMargin_[i];
  }
  if (rebuild) {
    for (std::size_t i = 0; i < n; ++i) {
      builtMargin_[i] = margin_[i];
      boxes_[i] = posed_[i].box();
      boxes_[i].min.array() -= 0.5 * skin_ + margin_[i];
      boxes_[i].max.array() += 0.5 * skin_ + margin_[i];
      builtPosition_[i] = state.bodies[i].position;
      builtOrientation_[i] = state.bodies[i].orientation;
    }
    candidates_ = overlappingPairs(boxes_, &stats_);
    builtOnce_ = true;
    ++broadPhaseBuilds_;
  }

  ContactHistory next;
  next.reserve(state.history.size());
  const auto pointVelocity = [&](int body, const Eigen::Vector3d& p) {
    return Eigen::Vector3d(velocity_[body] + angularVelocity_[body].cross(p - state.bodies[body].position));
  };
  // The forces of the contacts found_ between `first` (body, or -1 - wall) and body
  // `second`. They share the pair's spring and dashpot: contact k takes the weight
  // w_k = phi_k / sum phi, phi the sub-step mean of the spring alone (ContactLaw.hpp,
  // Pairs that touch at several places), so the pair's stiffness is the law's whatever
  // the number of contacts.
  const auto applyPair = [&](int first, int second) {
    if (found_.empty())
      return;
    const bool wall = first < 0;
    const DemBody& b = scene_.bodies[second];
    const int materialA = wall ? wallMaterial_ : scene_.bodies[first].material;
    const ContactParameters& p = scene_.contact.parameters(materialA, b.material);
    const NormalLaw law = normalLaw(first, second);
    const NormalLaw springOnly{law.model, law.stiffness, 0.0};
    relative_.resize(found_.size());
    weight_.resize(found_.size());
    double total = 0.0;
    for (std::size_t k = 0; k < found_.size(); ++k) {
      const ContactGeometry& g = found_[k];
      const Eigen::Vector3d va = wall ? scene_.walls[-1 - first].velocity : pointVelocity(first, g.point);
      relative_[k] = pointVelocity(second, g.point) - va;
      weight_[k] = std::max(0.0, meanNormalForce(springOnly, g.depth, -relative_[k].dot(g.normal), h));
      total += weight_[k];
    }
    if (!(total > 0.0))
      return; // no touch in the sub-step's window
    for (std::size_t k = 0; k < found_.size(); ++k) {
      const ContactGeometry& g = found_[k];
      const double w = weight_[k] / total;
      if (!(w > 0.0))
        continue;
      const NormalLaw share{law.model, w * law.stiffness, w * law.damping};
      const double normalSpeed = relative_[k].dot(g.normal);
      ContactRecord r;
      r.first = first;
      r.second = second;
      r.normalForce = meanNormalForce(share, g.depth, -normalSpeed, h);
      r.stiffness = normalStiffness(share, g.depth);
      r.normalEnergy = normalEnergy(share, g.depth);
      r.tangentialStiffness = p.tangentialStiffnessRatio * r.stiffness;
      if (g.depth > 0.0) {
        const ContactKey key{first, second, g.featureA, g.featureB};
        const auto old = std::lower_bound(state.history.begin(), state.history.end(), key,
                                          [](const ContactHistoryEntry& e, const ContactKey& x) { return e.key < x; });
        Eigen::Vector3d spring =
            (old != state.history.end() && old->key == key) ? old->spring : Eigen::Vector3d::Zero();
        const Eigen::Vector3d vt = relative_[k] - normalSpeed * g.normal;
        r.tangentialForce =
            tangentialForce(spring, g.normal, vt, r.tangentialStiffness,
                            p.tangentialStiffnessRatio * normalDamping(share, g.depth),
                            p.friction * std::max(r.normalForce, 0.0), accumulate ? h : 0.0);
        r.spring = spring;
        Eigen::Vector3d rolling =
            (old != state.history.end() && old->key == key) ? old->rolling : Eigen::Vector3d::Zero();
        if (p.rollingFriction > 0.0) {
          // Rolling friction (ContactLaw.hpp, Rolling): the spring-slider of the tangential
          // law on the relative rolling rotation, k_r = k_t R^2, c_r = c_t R^2, capped at
          // mu_r R F_n; R = R_a R_b / (R_a + R_b) of the centres' distances to the point.
          const double rb = (g.point - state.bodies[second].position).norm();
          const double ra = wall ? infinity : (g.point - state.bodies[first].position).norm();
          const double R = wall ? rb : ra * rb / (ra + rb);
          const Eigen::Vector3d omega = angularVelocity_[second] - (wall ? Eigen::Vector3d::Zero().eval()
                                                                         : angularVelocity_[first]);
          const Eigen::Vector3d roll = omega - omega.dot(g.normal) * g.normal;
          r.rollingStiffness = r.tangentialStiffness * R * R;
          r.rollingMoment = tangentialForce(rolling, g.normal, roll, r.rollingStiffness,
                                            p.tangentialStiffnessRatio * normalDamping(share, g.depth) * R * R,
                                            p.rollingFriction * R * std::max(r.normalForce, 0.0), accumulate ? h : 0.0);
          r.rolling = rolling;
        }
        next.push_back({key, spring, rolling});
      }
      const Eigen::Vector3d f = r.normalForce * g.normal + r.tangentialForce;
      state.contact[second].force += f;
      state.contact[second].moment += (g.point - state.bodies[second].position).cross(f) + r.rollingMoment;
      if (!wall) {
        state.contact[first].force -= f;
        state.contact[first].moment -= (g.point - state.bodies[first].position).cross(f) + r.rollingMoment;
      }
      // Records keep the contact, not its manifold.
      r.geometry.normal = g.normal;
      r.geometry.depth = g.depth;
      r.geometry.point = g.point;
      r.geometry.featureA = g.featureA;
      r.geometry.featureB = g.featureB;
      state.contacts.push_back(std::move(r));
    }
  };

  for (std::size_t w = scene_.walls.size(); w-- > 0;) {
    const ContactPlane& plane = scene_.walls[w].plane;
    for (std::size_t i = 0; i < n; ++i) {
      if (!movesByContact(scene_.bodies[i]))
        continue;
      if (lowestAlong(posed_[i].box(), plane.normal) - plane.offset >= margin_[i])
        continue;
      found_.clear();
      detectWallContacts(plane, posed_[i], margin_[i], found_);
      applyPair(-1 - static_cast<int>(w), static_cast<int>(i));
    }
  }
  for (const auto& [i, j] : candidates_) {
    if (!movesByContact(scene_.bodies[i]) && !movesByContact(scene_.bodies[j]))
      continue;
    found_.clear();
    detectBodyContacts(posed_[i], posed_[j], margin_[i] + margin_[j], found_);
    applyPair(i, j);
  }
  // The walls' contacts come first (negative keys, walls from the last), then the body
  // pairs in order: mostly sorted already (meshes' contacts seen from the other body are not).
  const auto byKey = [](const ContactHistoryEntry& a, const ContactHistoryEntry& b) { return a.key < b.key; };
  if (!std::is_sorted(next.begin(), next.end(), byKey))
    std::sort(next.begin(), next.end(), byKey);
  state.history = std::move(next);
}

std::vector<DemLoad> DemStepper::advance(DemState& state, double dt, const std::vector<DemLoad>& held)
{
  const std::size_t n = scene_.bodies.size();
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw core::Error("DEM: the interval to advance must be positive and finite, got " + detail::number(dt));
  if (!held.empty() && held.size() != n)
    throw core::Error("DEM: " + std::to_string(held.size()) + " held loads given for " + std::to_string(n) + " bodies");
  if (state.bodies.size() != n || state.contact.size() != n || state.previousContact.size() != n)
    throw core::Error("DEM: the state does not belong to this scene (" + std::to_string(state.bodies.size()) +
                      " bodies for " + std::to_string(n) + "); make it with DemStepper::start");
  const long steps = std::isfinite(substep_) ? std::max(1L, static_cast<long>(std::ceil(dt / substep_ - 1e-9))) : 1L;
  const double h = dt / static_cast<double>(steps);
  const auto external = [&](std::size_t i) { return held.empty() ? DemLoad{} : held[i]; };

  std::vector<DemLoad> mean(n);
  std::vector<Eigen::Vector3d> halfW(n, Eigen::Vector3d::Zero());
  for (long step = 0; step < steps; ++step) {
    const double t = state.time;
    // a(t + 3h/4) = a(t) + (3h/4) (a(t) - a(t - h_before)) / h_before; nothing to go by at the start.
    const double extrapolate = state.previousSubstep > 0.0 ? 0.75 * h / state.previousSubstep : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const DemBody& b = scene_.bodies[i];
      RigidBodyState& s = state.bodies[i];
      mean[i].force += 0.5 * h * state.contact[i].force;
      mean[i].moment += 0.5 * h * state.contact[i].moment;
      if (b.motion == BodyMotion::fixed) {
        s.velocity.setZero();
        s.angularVelocity.setZero();
        velocity_[i].setZero();
        angularVelocity_[i].setZero();
        continue;
      }
      if (b.motion == BodyMotion::prescribed) {
        const PrescribedVelocity middle = prescribedAt(b.prescribed, t + 0.5 * h, b.name);
        s.position += h * middle.velocity;
        s.orientation = (rotationQuaternion(h * middle.angularVelocity) * s.orientation).normalized();
        const PrescribedVelocity end = prescribedAt(b.prescribed, t + h, b.name);
        s.velocity = velocity_[i] = end.velocity;
        s.angularVelocity = angularVelocity_[i] = end.angularVelocity;
        continue;
      }
      const DemLoad e = external(i);
      const DemLoad& now = state.contact[i];
      const DemLoad& before = state.previousContact[i];
      const Eigen::Vector3d a = inPlane(b.planeNormal, (now.force + e.force) / b.mass + scene_.gravity);
      const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
      const Eigen::Vector3d W = R.transpose() * s.angularVelocity;
      const Eigen::Vector3d Wdot = angularRate(i, R, W, now.moment + e.moment);
      s.velocity += 0.5 * h * a; // v^{1/2}
      halfW[i] = W + 0.5 * h * Wdot;
      s.position += h * s.velocity;
      s.orientation = (s.orientation * rotationQuaternion(h * halfW[i])).normalized();
      // The velocities at the new positions, for the dashpots: v^{1/2} + h/2 a(t + 3h/4),
      // the contact's rate extrapolated linearly from the last two evaluations.
      const Eigen::Vector3d aAhead = a + inPlane(b.planeNormal, extrapolate * (now.force - before.force) / b.mass);
      // (the rate's change with the moment: angularRate at W = 0, linear in M)
      const Eigen::Vector3d WdotAhead =
          Wdot + extrapolate * angularRate(i, R, Eigen::Vector3d::Zero(), now.moment - before.moment);
      velocity_[i] = s.velocity + 0.5 * h * aAhead;
      angularVelocity_[i] = s.orientation.toRotationMatrix() * (halfW[i] + 0.5 * h * WdotAhead);
    }
    state.time = t + h;
    state.previousContact = state.contact;
    state.previousSubstep = h;
    evaluate(state, h, true);
    for (std::size_t i = 0; i < n; ++i) {
      const DemBody& b = scene_.bodies[i];
      mean[i].force += 0.5 * h * state.contact[i].force;
      mean[i].moment += 0.5 * h * state.contact[i].moment;
      if (b.motion != BodyMotion::free)
        continue;
      RigidBodyState& s = state.bodies[i];
      const DemLoad e = external(i);
      s.velocity += 0.5 * h * inPlane(b.planeNormal, (state.contact[i].force + e.force) / b.mass + scene_.gravity);
      const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
      const Eigen::Vector3d W = halfW[i] + 0.5 * h * angularRate(i, R, halfW[i], state.contact[i].moment + e.moment);
      s.angularVelocity = R * W;
    }
  }
  for (auto& m : mean) {
    m.force /= dt;
    m.moment /= dt;
  }
  // The velocities the next evaluation starts from are the state's.
  for (std::size_t i = 0; i < n; ++i) {
    velocity_[i] = state.bodies[i].velocity;
    angularVelocity_[i] = state.bodies[i].angularVelocity;
  }
  return mean;
}

DemEnergy DemStepper::energy(const DemState& state) const
{
  DemEnergy e;
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    const DemBody& b = scene_.bodies[i];
    if (b.motion != BodyMotion::free)
      continue;
    const RigidBodyState& s = state.bodies[i];
    const Eigen::Vector3d W = s.orientation.conjugate() * s.angularVelocity;
    e.kinetic += 0.5 * b.mass * s.velocity.squaredNorm() + 0.5 * W.dot(b.inertiaBody * W);
    e.potential -= b.mass * scene_.gravity.dot(s.position);
  }
  for (const ContactRecord& r : state.contacts)
    if (r.geometry.depth > 0.0)
      e.elastic += r.normalEnergy + 0.5 * r.tangentialStiffness * r.spring.squaredNorm() +
                   0.5 * r.rollingStiffness * r.rolling.squaredNorm();
  return e;
}

} // namespace gcsph::solids
