// A body lying on the symmetry planes of a slab (tutorials/settlingCylinder, the paper's
// 3.2: the prism spans the slab and continues through the planes as its mirror image;
// solids/SymmetryPlaneFaces.hpp): the end faces on the planes get no particles, the
// placement checks accept such a body and refuse the set-ups whose faces see no fluid,
// every surface particle's wall pressure (25) is well-posed (the caps delta0/2 off the
// planes, which made the tutorial's quick run unstable at 0.67 ms, are not), the
// surface-acceleration feedback of (25) on the loads has a gain below 1 in every direction,
// and a coupled run settles straight down, symmetric to round-off.
#include "PrismSlabSupport.hpp"
#include "core/Error.hpp"
#include "parallel/DeviceArray.hpp"
#include "solids/BodyPlacementChecks.hpp"
#include "solids/CoupledSolver.hpp"
#include "solids/SymmetryPlaneImages.hpp"
#include "sph/NeighbourSearch.hpp"
#include "sph/QuinticKernel.hpp"
#include "sph/WallPressure.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <set>

using namespace gcsph;
using Eigen::Vector3d;

namespace {

const double pi = std::numbers::pi;

std::string placementError(const std::vector<solids::BodyDefinition>& bodies, const geometry::BoxDomain& domain,
                           double delta0)
{
  try {
    solids::checkInsideDomain(bodies, domain, delta0);
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().file, "constant/solidsDict");
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return {};
}

solids::SolidsDict bodyText(const std::string& body)
{
  return solids::readSolidsDict(
      core::Dictionary::parse("gravity (0 -9.81 0);\nbodies\n{\n    b { " + body + " density 1250; }\n}\n",
                              "constant/solidsDict"),
      ".");
}

// The solidSurface particles of a case whose (25) falls back (no fluid along the normal, or
// a fluid-side B that falls back), from one wall-pressure pass over the case as built.
int surfaceFallbacks(const test::PrismSlabCase& c)
{
  const auto exec = parallel::Exec::cpu();
  particles::ParticleStore<double> store(c.store, parallel::Backend::cpu);
  const double R = c.settings.support * c.settings.delta0;
  sph::PeriodicBox<double> box;
  box.lower = c.settings.lower;
  box.length = c.settings.upper - c.settings.lower;
  sph::NeighbourSearch<double> search(exec, box, R);
  store.reorder(exec, search.sort(store.position().cview()));
  search.buildCsr(store.position().cview());
  const auto v = store.cview();
  const Index n = v.n;
  parallel::DeviceArray<double> volume(exec.backend, n), p(exec.backend, n);
  parallel::DeviceArray<Vec3d> lapU(exec.backend, n);
  parallel::DeviceArray<std::int32_t> fellBack(exec.backend, n);
  lapU.zero();
  fellBack.zero();
  for (Index i = 0; i < n; ++i)
    volume.view()[i] = v.mass[i] / v.rho[i];
  sph::WallPressureInputs<double> in{v.kind, v.normal, v.rho, v.p, lapU.cview(), {}, c.settings.nu};
  sph::wallPressure<double>(exec, sph::QuinticKernel<double>(R / 3), search.csr(v.position), volume.cview(), in,
                            sph::ParticleRange::all(n), sph::WallPressureOutput<double>{p.view(), fellBack.view()});
  int bad = 0;
  for (Index i = 0; i < n; ++i)
    bad += v.kind[i] == particles::ParticleKind::solidSurface && fellBack.view()[i] != 0;
  return bad;
}

} // namespace

TEST(SymmetryPlaneFaces, ThePrismsEndFacesOnTheSymmetryPlanesGetNoSamples)
{
  const test::PrismSlab o;
  const double depth = o.cellsZ * o.delta0, r = o.radius;
  const geometry::BoxDomain domain = test::slabDomain(o);
  const solids::SolidsDict dict = test::slabSolidsDict(o);
  const solids::PlacedBody placed(dict.bodies[0]);
  const geometry::SurfaceSamples all = dict.bodies[0].shape->sampleSurface(o.delta0);
  const solids::SymmetryPlaneSampling s = solids::withoutSymmetryPlaneFaces(placed, all, domain);
  // The two 12-gon ends (area 3 r^2 each) are left out, nothing else.
  EXPECT_NEAR(s.droppedArea[4], 3 * r * r, 1e-12 * r * r);
  EXPECT_NEAR(s.droppedArea[5], 3 * r * r, 1e-12 * r * r);
  for (int f = 0; f < 4; ++f)
    EXPECT_EQ(s.droppedArea[std::size_t(f)], 0.0) << geometry::faceNames[std::size_t(f)];
  EXPECT_EQ(s.dropped + s.kept.size(), all.size());
  // The sides remain: 12 faces of one column (width 2 r sin 15 deg = 1.29 delta0) by
  // cellsZ rows, at the fluid layers' z = (k + 1/2) delta0, their area that of the sides.
  EXPECT_EQ(s.kept.size(), std::size_t(12 * o.cellsZ));
  EXPECT_NEAR(s.kept.totalArea(), 12 * 2 * r * std::sin(pi / 12) * depth, 1e-12 * r * depth);
  std::set<long> rows;
  for (std::size_t i = 0; i < s.kept.size(); ++i) {
    EXPECT_EQ(s.kept.normal[i].z, 0.0) << "a side normal lies in the plane of the section";
    const Vector3d x = placed.toWorld(Vector3d(s.kept.position[i].x, s.kept.position[i].y, s.kept.position[i].z));
    const double k = x.z() / o.delta0 - 0.5;
    EXPECT_NEAR(k, std::round(k), 1e-9) << "row at z = " << x.z();
    rows.insert(std::lround(k));
  }
  EXPECT_EQ(rows.size(), std::size_t(o.cellsZ));

  // Only symmetry faces count, and only a sample on the plane facing out of the domain.
  const double tol = solids::domainTolerance(domain);
  EXPECT_EQ(solids::symmetryFaceUnder(domain, Vector3d(1e-3, 1e-3, 0), Vector3d(0, 0, -1), tol), 4);
  EXPECT_EQ(solids::symmetryFaceUnder(domain, Vector3d(1e-3, 1e-3, depth), Vector3d(0, 0, 1), tol), 5);
  EXPECT_EQ(solids::symmetryFaceUnder(domain, Vector3d(1e-3, 1e-3, 0), Vector3d(0, 0, 1), tol), -1);
  EXPECT_EQ(solids::symmetryFaceUnder(domain, Vector3d(1e-3, 1e-3, 3 * tol), Vector3d(0, 0, -1), tol), -1);
  EXPECT_EQ(solids::symmetryFaceUnder(domain, Vector3d(0, 1e-3, 1e-3), Vector3d(-1, 0, 0), tol), -1) << "a wall";
  test::PrismSlab walls = o;
  walls.symmetryZ = false;
  EXPECT_EQ(solids::withoutSymmetryPlaneFaces(placed, all, test::slabDomain(walls)).dropped, 0u);
  test::PrismSlab shorter = o; // the caps delta0 off the planes: sampled
  shorter.length = depth - 2 * o.delta0;
  const solids::SolidsDict d2 = test::slabSolidsDict(shorter);
  EXPECT_EQ(solids::withoutSymmetryPlaneFaces(solids::PlacedBody(d2.bodies[0]),
                                              d2.bodies[0].shape->sampleSurface(o.delta0), domain)
                .dropped,
            0u);
}

TEST(BodyPlacementChecks, ABodyMayLieOnASymmetryPlaneWithAFlatFaceCoveringItsSection)
{
  const test::PrismSlab o;
  const double d0 = o.delta0, depth = o.cellsZ * d0;
  const geometry::BoxDomain domain = test::slabDomain(o);
  // The prism spanning the slab between its symmetry planes: accepted.
  EXPECT_NO_THROW(solids::checkInsideDomain(test::slabSolidsDict(o).bodies, domain, d0));
  // One end on a plane, the other delta0 off the other plane: accepted (a half-body model).
  EXPECT_NO_THROW(solids::checkInsideDomain(
      bodyText(
          "shape { type prism; sides 12; radius 1.25e-3; length 1.5e-3; axis (0 0 1); } position (4e-3 4e-3 7.5e-4);")
          .bodies,
      domain, d0));
  // The same prism between walls touches them.
  test::PrismSlab walls = o;
  walls.symmetryZ = false;
  const std::string wall = placementError(test::slabSolidsDict(walls).bodies, test::slabDomain(walls), d0);
  EXPECT_NE(wall.find("body 'cylinder' touches the zMin face of the domain (noSlip)"), std::string::npos) << wall;
  // The tutorial's old prism, l = B - delta0: its caps delta0/2 off the planes, no fluid
  // between (the run went unstable): refused, with what to do.
  test::PrismSlab caps = o;
  caps.length = depth - d0;
  const std::string gap = placementError(test::slabSolidsDict(caps).bodies, domain, d0);
  EXPECT_NE(gap.find("body 'cylinder' has a flat face 0.00025 m from the zMin face of the domain (symmetry), parallel"),
            std::string::npos)
      << gap;
  EXPECT_NE(gap.find("no fluid layer fits between them"), std::string::npos) << gap;
  EXPECT_NE(gap.find("or onto the plane"), std::string::npos) << gap;
  caps.length = depth - 2 * d0; // delta0 off the planes: the first fluid layer fits
  EXPECT_NO_THROW(solids::checkInsideDomain(test::slabSolidsDict(caps).bodies, domain, d0));
  // Touching a symmetry plane with less than a flat face covering the section: a sphere,
  // a cuboid on an edge.
  const std::string sphere =
      placementError(bodyText("shape { type sphere; radius 1e-3; } position (4e-3 4e-3 1e-3);").bodies, domain, d0);
  EXPECT_NE(sphere.find("touches the zMin face of the domain (symmetry) without lying on it with a flat face"),
            std::string::npos)
      << sphere;
  const std::string edge = placementError(
      bodyText("shape { type cuboid; size (1e-3 1e-3 1e-3); } position (4e-3 4e-3 7.0710678118654757e-4); "
               "orientation { axis (1 0 0); angle 45; }")
          .bodies,
      domain, d0);
  EXPECT_NE(edge.find("0 m^2 of its"), std::string::npos) << edge;
}

TEST(SolidSurfaceParticles, TheWallPressureIsWellPosedAtEverySurfaceParticleOfTheSlabPrism)
{
  // With the ends on the planes (unsampled) every side particle sees fluid along its normal.
  const test::PrismSlab o;
  EXPECT_EQ(surfaceFallbacks(test::buildPrismSlab(o)), 0);
  // The control, the old set-up that the placement check now refuses: caps delta0/2 off the
  // planes, sampled; (25) has no fluid along their normals and falls back on the caps (their
  // 2 x 16 particles at this size), one fluid particle at the edge of a cap particle's
  // support away from the near-singular value that made the tutorial unstable.
  test::PrismSlab caps = o;
  caps.length = o.cellsZ * o.delta0 - o.delta0;
  const test::PrismSlabCase c = test::buildPrismSlab(caps);
  const int bad = surfaceFallbacks(c);
  std::printf("caps delta0/2 off the symmetry planes: %d of %lld surface particles without fluid along their normal\n",
              bad, static_cast<long long>(c.surfaceParticles));
  EXPECT_GT(bad, 0);
}

TEST(CoupledSolver, TheSurfaceAccelerationFeedbackOfTheSlabPrismHasAGainBelowOne)
{
  // (25) puts the surface particles' acceleration into their pressure, whose loads give the
  // body's next acceleration: an explicit loop, stable while the load's response to the
  // acceleration, per unit acceleration and body mass (inertia), stays below 1. Imposed
  // through the records' loads (no gravity: a = F / m, alpha = M / I at rest) on a fluid at
  // rest with p = 0, whose loads are then the response alone.
  const test::PrismSlab o;
  const test::PrismSlabCase c = test::buildPrismSlab(o);
  const solids::RigidBody& b = c.bodies[0].body;
  const char* names[6] = {"a_x", "a_y", "a_z", "alpha_x", "alpha_y", "alpha_z"};
  for (int k = 0; k < 6; ++k) {
    std::vector<solids::BodyRecord> records = c.bodies;
    const double scale = k < 3 ? b.mass : b.inertiaBody(k - 3, k - 3);
    (k < 3 ? records[0].loads.pressureForce : records[0].loads.pressureMoment)[k % 3] = scale; // unit rate
    solids::CoupledSolver<double> solver(parallel::Exec::cpu(), c.settings, c.store, records, Vector3d::Zero(), 0.0);
    ASSERT_NEAR(k < 3 ? solver.accelerations()[0].linear[k] : solver.accelerations()[0].angular[k - 3], 1.0, 1e-12);
    solver.measureLoads(0.0);
    const solids::BodyLoads& l = solver.loads()[0];
    const Vector3d f = l.pressureForce + l.viscousForce, m = l.pressureMoment + l.viscousMoment;
    const double gain = -(k < 3 ? f[k] : m[k - 3]) / scale;
    std::printf("slab prism: response of the loads to a unit %s: gain %.4g\n", names[k], gain);
    EXPECT_LT(std::abs(gain), 1.0) << names[k];
    EXPECT_GE(gain, 0.0) << names[k] << ": the fluid resists the acceleration";
    if (k == 2) { // no surface particle has a normal along z: nothing responds
      EXPECT_EQ(f, Vector3d::Zero());
      EXPECT_EQ(m, Vector3d::Zero());
    }
  }
}

TEST(CoupledSolver, APrismSpanningASymmetrySlabSettlesStraightDown)
{
  const test::PrismSlab o;
  const test::PrismSlabCase c = test::buildPrismSlab(o);
  solids::CoupledSolver<double> solver(parallel::Exec::cpu(), c.settings, c.store, c.bodies, c.gravity, 0.0);
  const int steps = 30;
  double t = 0;
  for (int k = 0; k < steps; ++k, t += c.settings.dt) {
    solver.step(t);
    ASSERT_FALSE(solver.checkStability().has_value()) << "step " << k + 1;
  }
  const solids::RigidBodyState& s = solver.bodies()[0].state;
  const double g = 9.81, ratio = o.density / c.settings.rho0;
  const double free = (1 - 1 / ratio) * g * t, addedMass = (ratio - 1) / (ratio + 1) * g * t;
  std::printf(
      "slab prism after %d steps: U = (%.3g %.6g %.3g) m/s, omega = (%.3g %.3g %.3g) 1/s; (1 - rho_f/rho_s) g t "
      "= %.4g, inviscid added mass %.4g m/s\n",
      steps, s.velocity.x(), s.velocity.y(), s.velocity.z(), s.angularVelocity.x(), s.angularVelocity.y(),
      s.angularVelocity.z(), free, addedMass);
  const double u = -s.velocity.y();
  EXPECT_GT(u, 0.5 * addedMass);
  EXPECT_LT(u, free);
  // Mirror symmetric about the slab's mid-plane and about x = the centre: only U_y.
  EXPECT_LT(std::abs(s.velocity.x()), 1e-9 * u);
  EXPECT_LT(std::abs(s.velocity.z()), 1e-9 * u);
  EXPECT_LT(s.angularVelocity.norm() * o.radius, 1e-9 * u);
  EXPECT_LT(std::abs(s.position.z() - 0.5 * o.cellsZ * o.delta0), 1e-12 * o.delta0) << "the ends stay on the planes";
  EXPECT_EQ(solver.bodyGuardInterventions(), 0);
}

TEST(SymmetryPlaneImages, AreTheSidesSamplesWithinReachReflectedInEachPlaneWithNoArea)
{
  const test::PrismSlab o; // 4 layers: sample rows at z = 0.5, 1.5, 2.5, 3.5 delta0
  const double depth = o.cellsZ * o.delta0;
  const geometry::BoxDomain domain = test::slabDomain(o);
  // The tutorials' prism: free, in the slab's plane (planarMotion along the planes' normal).
  const auto withMotion = [&](const std::string& motion) {
    std::ostringstream t;
    t.precision(17);
    t << "type prism; sides 12; radius " << o.radius << "; length " << depth << "; axis (0 0 1);";
    return bodyText("shape { " + t.str() + " } position (" + std::to_string(0.5 * o.cellsX * o.delta0) + " " +
                    std::to_string(0.5 * o.cellsY * o.delta0) + " " + std::to_string(0.5 * depth) + "); " + motion);
  };
  const solids::SolidsDict planar = withMotion("planarMotion (0 0 1);");
  const solids::BodyDefinition& b = planar.bodies[0];
  const solids::PlacedBody placed(b);
  const solids::SymmetryPlaneSampling s =
      solids::withoutSymmetryPlaneFaces(placed, b.shape->sampleSurface(o.delta0), domain);
  ASSERT_EQ(s.kept.size(), std::size_t(12 * o.cellsZ));
  // Within 1.2 delta0 of a plane: the row nearest each plane; within 3 delta0: three rows each.
  for (const auto& [reach, rows] : {std::pair{1.2, 1}, std::pair{3.0, 3}}) {
    const geometry::SurfaceSamples images = solids::symmetryPlaneImages(placed, b.body, s, domain, reach * o.delta0);
    ASSERT_EQ(images.size(), std::size_t(2 * 12 * rows)) << "reach " << reach;
    EXPECT_EQ(images.totalArea(), 0.0) << "images carry no load in (31)-(32)";
    // Each image is a kept sample reflected in z = 0 or z = depth, its normal reflected too.
    for (std::size_t i = 0; i < images.size(); ++i) {
      const Vector3d x = placed.toWorld(Vector3d(images.position[i].x, images.position[i].y, images.position[i].z));
      EXPECT_TRUE(x.z() < 0 || x.z() > depth) << "an image lies beyond a plane";
      const double plane = x.z() < 0 ? 0.0 : depth;
      bool found = false;
      for (std::size_t k = 0; k < s.kept.size() && !found; ++k) {
        const Vector3d y = placed.toWorld(Vector3d(s.kept.position[k].x, s.kept.position[k].y, s.kept.position[k].z));
        const Vector3d reflected(y.x(), y.y(), 2 * plane - y.z());
        found = (reflected - x).norm() < 1e-12 * o.delta0 && s.kept.normal[k].x == images.normal[i].x &&
                s.kept.normal[k].y == images.normal[i].y && -s.kept.normal[k].z == images.normal[i].z;
      }
      EXPECT_TRUE(found) << "image " << i << " at z = " << x.z() << " reflects no kept sample";
    }
  }
  // Only bodies whose motion keeps the reflection get images.
  EXPECT_TRUE(solids::keepsMirrorImage(b.body, 2));
  EXPECT_FALSE(solids::keepsMirrorImage(b.body, 0)) << "planar in z, mirrored in x: no";
  for (const auto& [motion, expected] : {std::pair{std::string(""), false}, std::pair{std::string("motion fixed;"), true},
                                         std::pair{std::string("planarMotion (1 0 0);"), false}}) {
    const solids::SolidsDict d = withMotion(motion);
    EXPECT_EQ(solids::symmetryPlaneImages(solids::PlacedBody(d.bodies[0]), d.bodies[0].body, s, domain, 3 * o.delta0)
                  .size() > 0,
              expected)
        << "'" << motion << "'";
  }
  // No plane under the body, no images: the same prism between walls.
  test::PrismSlab walls = o;
  walls.symmetryZ = false;
  const solids::SymmetryPlaneSampling w =
      solids::withoutSymmetryPlaneFaces(placed, b.shape->sampleSurface(o.delta0), test::slabDomain(walls));
  EXPECT_EQ(solids::symmetryPlaneImages(placed, b.body, w, test::slabDomain(walls), 3 * o.delta0).size(), 0u);
}

TEST(CoupledSolver, ThePrismsMirrorImagesTakeTheirPartnersValuesAndTheFallStaysStraight)
{
  // The slab prism with planarMotion and gcsphMeshSolids's mirror images beyond the planes
  // (SymmetryPlaneImages.hpp): through the solver's mirror partners (sph/MirrorPartners.hpp)
  // every image carries exactly its partner's p and rho after the steps, and the mirror
  // symmetric fall stays straight to round-off (with the images' own (25) it did not: the
  // far images saw no fluid and kept p = 0, and fallbacks at some images but not at their
  // mirror twins broke the symmetry to 7e-10 in tutorials/settlingCylinder -quick).
  test::PrismSlab o;
  o.planar = true;
  o.images = true;
  const test::PrismSlabCase c = test::buildPrismSlab(o);
  solids::CoupledSolver<double> solver(parallel::Exec::cpu(), c.settings, c.store, c.bodies, c.gravity, 0.0);
  double t = 0;
  for (int k = 0; k < 20; ++k, t += c.settings.dt) {
    solver.step(t);
    ASSERT_FALSE(solver.checkStability().has_value()) << "step " << k + 1;
  }
  const auto v = solver.store().cview();
  const double depth = o.cellsZ * o.delta0;
  int images = 0, moving = 0;
  for (Index i = 0; i < v.n; ++i) {
    if (v.kind[i] != particles::ParticleKind::solidSurface || v.area[i] != 0.0)
      continue;
    ++images;
    const Vec3d x = v.position[i];
    const Vec3d y{x.x, x.y, x.z < 0 ? -x.z : 2 * depth - x.z};
    Index partner = -1;
    for (Index j = 0; j < v.n; ++j)
      if (v.kind[j] == particles::ParticleKind::solidSurface && v.area[j] > 0 && norm(v.position[j] - y) < 1e-9 * o.delta0)
        partner = j;
    ASSERT_GE(partner, 0) << "image " << i << " at z = " << x.z;
    EXPECT_EQ(v.p[i], v.p[partner]) << "image at z = " << x.z;
    EXPECT_EQ(v.rho[i], v.rho[partner]);
    moving += v.p[partner] != 0.0;
  }
  EXPECT_EQ(images, 2 * 12 * 3) << "three rows of 12 within R = 3 delta0 of each plane";
  EXPECT_GT(moving, images / 2) << "the partners' pressures have moved off 0";
  EXPECT_EQ(solver.diagnostics().boundaryFallbacks, 0) << "no image falls back";
  const solids::RigidBodyState& s = solver.bodies()[0].state;
  const double u = -s.velocity.y();
  EXPECT_GT(u, 0);
  EXPECT_LT(std::abs(s.velocity.x()), 1e-12 * u);
  EXPECT_LT(s.angularVelocity.norm() * o.radius, 1e-12 * u);
}
