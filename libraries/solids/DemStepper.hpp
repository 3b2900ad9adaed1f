#pragma once
// DEM stepping (NUMERICS.md "Solids (2.6)": the contact forces F_c, M_c of (34)-(35),
// "sub-stepped when the contact time scale is shorter than the SPH step"): bodies under
// gravity, held loads and contact, advanced over an interval in sub-steps.
//
// Sub-step. A collision of contact time t_c (a Hertz pair's: at its impactSpeed, for the
// lightest and smallest bodies of its materials) is resolved by h = t_c / 20 (ContactSettings'
// substepsPerContactTime): the damped normal oscillation's w_d h = pi / 20 (w0 h = 0.19
// at e = 0.1), for which the scheme below is stable (w0 h < 2) with a phase error of about
// (w0 h)^2 / 24 = 0.2 %; the restitution and the contact time come out within 0.9 % and
// 0.1 % for e = 0.1 ... 0.9 (tests/solids/DemCollisionTest).
// The longest sub-step is the shortest t_c of the material pairs in the scene over 20; an
// interval dt is cut into n = ceil(dt / that) equal sub-steps.
//
// Scheme: kick-drift-kick (velocity Verlet, symplectic for the conservative part), the
// rotation in the body frame as RigidBodyMotion.hpp has it, one force evaluation per sub-step:
//   v^{1/2} = v + h/2 F/m,   W^{1/2} = W + h/2 I^{-1} (R^T M - W x I W)       [W = R^T w]
//   x' = x + h v^{1/2},      q' = q exp(h W^{1/2})                            (rotationQuaternion)
//   F', M' = loads at x', q' with the velocities v* = v^{1/2} + h/2 a(t + 3h/4), W* alike,
//   v' = v^{1/2} + h/2 F'/m, W' = W^{1/2} + h/2 I^{-1} (R'^T M' - W^{1/2} x I W^{1/2}),
// where a(t + 3h/4) = a + (3/4)(a - a_before) extrapolates the contact's part of the rate
// linearly from the last two evaluations: v* is then v(t + h) to second order, the
// midpoint rule for v(t + h) - v(t + h/2). Why: the dashpots and friction need the velocity
// at the time of the positions. v^{1/2} is half a sub-step old: at h = t_c / 20 that adds
// |ln e| / 20 to the dashpot's effect, a rebound 21 % slow at e = 0.1. The first-order
// prediction v^{1/2} + h/2 a still leaves it 4.1 % slow there (1.8 % at e = 0.3); the
// extrapolated one is within 0.9 % for e >= 0.1 at every phase of the touch (a model
// oscillator, 34 phases), one force evaluation per sub-step; an implicit solve for v'
// (iterating the evaluation) does no better (1.3 %). The force evaluation holds the only
// state a contact keeps: the tangential and rolling springs (ContactHistory.hpp), and the
// state the last two evaluations' loads (with the springs, what <time>/contacts saves for a
// restart: ContactState.hpp). Fixed bodies do not move; prescribed bodies
// follow their table (the velocity at the sub-step's middle moves them), and contact moves
// neither: contact forces act on free bodies only (a pair of bodies that contact cannot
// move is skipped).
//
// Loads per free body: the contact's, `held` (per call: in the coupled solver the fluid's
// (31)-(32) and (28), held over the sub-steps of a fluid stage) and m g with the scene's
// gravity (pure DEM: the weight; a coupled scene sets gravity zero and holds (28)).
// advance returns the contact force and moment averaged over the interval (the impulse over
// dt), which is what BodyLoads::contactForce, contactMoment of (34)-(35) take
// (ARCHITECTURE.md, Contact).
//
// Host code in double: bodies are few (tens to thousands), so contact runs on the host, one
// thread; each sub-step poses every body and runs the narrow phase (ContactDetection.hpp)
// on the broad phase's pairs (ContactBroadPhase.hpp) and on the walls. The broad phase
// runs with the boxes widened by a skin of a tenth of the median body's bounding radius,
// and again only once a body has moved by half of that (a Verlet list of bodies): a pile
// at rest never reruns it.
#include "solids/ContactBroadPhase.hpp"
#include "solids/ContactGeometry.hpp"
#include "solids/ContactHistory.hpp"
#include "solids/ContactLaw.hpp"
#include "solids/ContactSettings.hpp"
#include "solids/ContactShape.hpp"
#include "solids/ContactWall.hpp"
#include "solids/PosedContactShape.hpp"
#include "solids/RigidBody.hpp"

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace gcsph::solids {

struct SolidsDict;

struct DemBody {
  std::string name;
  BodyMotion motion = BodyMotion::free;
  PrescribedMotion prescribed; // motion prescribed
  double mass = 0.0;
  Eigen::Matrix3d inertiaBody = Eigen::Matrix3d::Identity(); // about the centre, body frame
  Eigen::Vector3d planeNormal = Eigen::Vector3d::Zero();      // planar motion (PlanarConstraint.hpp); zero: none
  std::shared_ptr<const ContactShape> shape;                 // body frame
  int material = 0;                                          // in the scene's ContactSettings
};

struct DemScene {
  std::vector<DemBody> bodies;
  std::vector<ContactWall> walls;
  ContactSettings contact;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero(); // m g on every free body
};

// The scene of a case: its bodies (contact shapes from their shapes, meshes at the
// settings' meshSphereSpacing or their default), the walls of `domain` and
// constant/solidsDict's gravity as the weight (no buoyancy: pure DEM). core::Error when
// the solidsDict has no contact block.
DemScene demScene(const SolidsDict& solids, const geometry::BoxDomain& domain);

// Makes the scene's bodies those of a time folder's records (<time>/solids): the same names
// and motions in order, free bodies of the same mass (to 1e-9; solidsDict changed after
// gcsphMeshSolids otherwise), and takes their mass, inertia and prescribed tables (the
// records are what a run continues from). core::Error naming the body otherwise.
void adoptBodies(DemScene& scene, const std::vector<RigidBody>& bodies);

// A force and a moment about a body's centre of mass, world frame.
struct DemLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

// One contact at the state's time: who, where, and the forces on the second body (the
// first gets the opposite force at the same point).
struct ContactRecord {
  int first = 0;            // body index, or -1 - wall index
  int second = 0;           // body index
  ContactGeometry geometry; // without its manifold
  double normalForce = 0.0; // F_n of ContactLaw.hpp (the sub-step's mean)
  Eigen::Vector3d tangentialForce = Eigen::Vector3d::Zero();
  Eigen::Vector3d spring = Eigen::Vector3d::Zero(); // xi
  double stiffness = 0.0;                           // w dF/d(delta), w k_t: this contact's share
  double normalEnergy = 0.0;                        // of its share of the normal spring
  double tangentialStiffness = 0.0;                 // of the pair's (ContactLaw.hpp)
  Eigen::Vector3d rollingMoment = Eigen::Vector3d::Zero(); // M_r on the second body (rolling friction)
  Eigen::Vector3d rolling = Eigen::Vector3d::Zero();       // theta_r
  double rollingStiffness = 0.0;                           // k_r of this contact

  bool withWall() const { return first < 0; }
  int wall() const { return -1 - first; }
};

struct DemState {
  double time = 0.0;
  std::vector<RigidBodyState> bodies;
  // The contact loads at `time` (the last force evaluation), world, about each centre,
  // and those of the evaluation before, previousSubstep earlier (0 at the start): the
  // dashpots' velocity prediction extrapolates from them.
  std::vector<DemLoad> contact;
  std::vector<DemLoad> previousContact;
  double previousSubstep = 0.0;
  ContactHistory history;
  // At `time`, with depth > 0 or a non-zero force: the walls' (from the last wall), then
  // the body pairs', in order.
  std::vector<ContactRecord> contacts;
};

// Kinetic energy of the free bodies, their potential energy in the scene's gravity
// (-m g . x), and the energy in the contacts' springs (the normal spring's, normalEnergy of
// ContactLaw.hpp, + k_t |xi|^2 / 2 + k_r |theta_r|^2 / 2).
struct DemEnergy {
  double kinetic = 0.0;
  double potential = 0.0;
  double elastic = 0.0;
  double total() const { return kinetic + potential + elastic; }
};

class DemStepper {
public:
  // Throws core::Error naming the body for a missing shape, a free body without positive
  // finite mass or with an inertia that is not symmetric positive definite, a material not
  // in the scene's contact settings.
  explicit DemStepper(DemScene scene);

  const DemScene& scene() const { return scene_; }
  // The longest sub-step (see above); infinity when contact is off or nothing can touch.
  double substep() const { return substep_; }

  // The state at `time` with the bodies' states, its contact loads evaluated (new contacts,
  // springs at zero). One state per body (core::Error otherwise).
  DemState start(std::vector<RigidBodyState> bodies, double time = 0.0);

  // Advances `state` by dt (> 0) in equal sub-steps no longer than substep(), with `held`
  // (one per body, or empty for none) on the free bodies throughout. Returns each body's
  // contact force and moment averaged over the interval.
  std::vector<DemLoad> advance(DemState& state, double dt, const std::vector<DemLoad>& held = {});

  DemEnergy energy(const DemState& state) const;

  // Box tests of the broad phase so far (the count-based check that N bodies cost ~N),
  // and how many times it ran.
  const BroadPhaseStats& broadPhaseStats() const { return stats_; }
  long broadPhaseBuilds() const { return broadPhaseBuilds_; }

private:
  void evaluate(DemState& state, double h, bool accumulate);

  // The normal law of a contact between `first` (body, or -1 - wall) and body `second`.
  NormalLaw normalLaw(int first, int second) const;
  // dW/dt of body i under the world moment M ((35), or planar).
  Eigen::Vector3d angularRate(std::size_t i, const Eigen::Matrix3d& R, const Eigen::Vector3d& W,
                              const Eigen::Vector3d& M) const;

  DemScene scene_;
  std::vector<Eigen::Matrix3d> inertiaInverse_;
  std::vector<double> hertzAlpha_;  // per pair of materials: alpha(e) of a Hertz pair
  std::vector<double> hertzRadius_; // per body: R of Hertz's R* (ContactLaw.hpp)
  int wallMaterial_ = 0;
  double substep_ = 0.0;
  // Per-evaluation work space (kept to avoid allocation per sub-step).
  std::vector<PosedContactShape> posed_;
  std::vector<Eigen::Vector3d> velocity_, angularVelocity_; // at the evaluation
  std::vector<double> margin_;
  std::vector<geometry::Aabb> boxes_;
  std::vector<ContactGeometry> found_;
  // The broad phase's pairs, found with boxes widened by half the skin, and the poses they
  // were found at (see evaluate).
  double skin_ = 0.0;
  std::vector<std::pair<int, int>> candidates_;
  bool builtOnce_ = false;
  std::vector<Eigen::Vector3d> builtPosition_;
  std::vector<Eigen::Quaterniond> builtOrientation_;
  std::vector<double> builtMargin_;
  long broadPhaseBuilds_ = 0;
  std::vector<Eigen::Vector3d> relative_;
  std::vector<double> weight_;
  BroadPhaseStats stats_;
};

} // namespace gcsph::solids
