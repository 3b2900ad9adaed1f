#pragma once
// Test support for the coupled solver (tests/solids/coupling.cmake): a sphere in a closed
// box built in memory the way gcsphMeshSolids and gcsphFillFluid build it (the fluid
// lattice and the wall layer of geometry/BoxLattice.hpp, the sphere's surface particles of
// geometry::Sphere::sampleSurface with their body-frame X and N, the lattice carved
// delta0/2 around the sphere, FluidCarving.hpp), with the body's record of <time>/solids.
#include "geometry/BoxDomain.hpp"
#include "geometry/BoxLattice.hpp"
#include "geometry/Sphere.hpp"
#include "particles/ParticleStore.hpp"
#include "solids/RestingParticles.hpp"
#include "solids/FluidCarving.hpp"
#include "solids/PlacedBody.hpp"
#include "solids/RigidBody.hpp"
#include "solids/SolidsState.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/FluidSolverSettings.hpp"
#include "sph/TimeStepControl.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <memory>
#include <numbers>
#include <vector>

namespace gcsph::test {

struct SphereInBox {
  double delta0 = 1e-3;
  int cells = 10; // the cube's edge in delta0
  double radius = 3e-3;
  Eigen::Vector3d centre{5e-3, 5e-3, 5e-3};
  double density = 1000; // of the sphere
  solids::BodyMotion motion = solids::BodyMotion::free;
  Eigen::Vector3d gravity{0, -9.81, 0}; // on the solid (constant/solidsDict)
  bool gravityOnFluid = false;          // constant/g applyToFluid
  bool hydrostatic = false;             // p = rho0 g.(x - x_top), rho from the inverse of (4)
  double rho0 = 1000, nu = 1e-4, cs = 4;
};

struct CoupledCase {
  particles::ParticleStore<double> store;
  std::vector<solids::BodyRecord> bodies;
  sph::FluidSolverSettings settings;
};

inline Eigen::Vector3d eigen(const Vec3d& v)
{
  return {v.x, v.y, v.z};
}
inline Vec3d vec3(const Eigen::Vector3d& v)
{
  return Vec3d{v.x(), v.y(), v.z()};
}

// The closed cube [0, length]^3: every face noSlip.
inline geometry::BoxDomain closedBox(double length)
{
  geometry::BoxDomain domain;
  domain.min = Vec3d{0, 0, 0};
  domain.max = Vec3d{length, length, length};
  for (auto& f : domain.faces)
    f.type = geometry::FaceCondition::noSlip;
  return domain;
}

inline CoupledCase buildSphereInBox(const SphereInBox& o)
{
  const double length = o.cells * o.delta0;
  const geometry::BoxDomain domain = closedBox(length);

  CoupledCase c;
  sph::FluidSolverSettings& s = c.settings;
  s.delta0 = o.delta0;
  s.lower = domain.min;
  s.upper = domain.max;
  s.rho0 = o.rho0;
  s.nu = o.nu;
  s.cs = o.cs;
  s.dt = sph::timeStep({o.delta0, o.cs, o.nu, 0.1, 0.1 * o.cs});
  if (o.gravityOnFluid)
    s.gFluid = vec3(o.gravity);

  // The body: a sphere about its centre of mass (body frame = shape coordinates).
  const auto shape = std::make_shared<geometry::Sphere>(Eigen::Vector3d::Zero(), o.radius);
  const geometry::MassProperties mp = shape->massProperties();
  solids::BodyRecord r;
  r.body.name = "ball";
  r.body.motion = o.motion;
  r.body.density = o.density;
  r.body.volume = mp.volume;
  r.body.mass = o.density * mp.volume;
  r.body.inertiaBody = o.density * mp.inertia;
  r.body.state.position = o.centre;
  r.projectedArea = std::numbers::pi * o.radius * o.radius;
  r.characteristicLength = 2 * o.radius;
  c.bodies.push_back(r);

  const geometry::FluidLattice lattice =
      geometry::fillFluidRegions(domain, {geometry::BoxRegion{"all", domain.min, domain.max, {}}}, o.delta0);
  const solids::PlacedBody placed(shape, Eigen::Vector3d::Zero(), r.body.state);
  const solids::FluidCarving carving = solids::carveFluid(lattice.position, {placed}, solids::fluidGap(o.delta0));
  const geometry::BoundaryLayer walls = geometry::boundaryLayer(domain, o.delta0);
  const geometry::SurfaceSamples surface = shape->sampleSurface(o.delta0);

  const Index nf = static_cast<Index>(lattice.position.size() - carving.removed());
  const Index nw = static_cast<Index>(walls.position.size());
  const Index ns = static_cast<Index>(surface.size());
  c.store = particles::ParticleStore<double>(parallel::Backend::cpu, nf + nw + ns);
  c.store.setBodyFrame(true);
  auto v = c.store.view();
  RestingParticles filler(c.store, o.rho0, o.delta0);
  for (std::size_t i = 0; i < lattice.position.size(); ++i)
    if (carving.keep[i])
      filler.add(lattice.position[i], particles::ParticleKind::fluid, Vec3d{}, 0.0, -1);
  for (std::size_t i = 0; i < walls.position.size(); ++i)
    filler.add(walls.position[i], particles::ParticleKind::wall, walls.normal[i], walls.area[i], -1);
  for (std::size_t i = 0; i < surface.size(); ++i) { // x = x_b + X, n = N (identity orientation)
    filler.add(vec3(o.centre) + surface.position[i], particles::ParticleKind::solidSurface, surface.normal[i],
                  surface.area[i], 0, surface.position[i], surface.normal[i]);
  }
  if (o.hydrostatic) {
    // p = rho0 (g.x - min over the box of g.x): zero on the face the weight points away from.
    const Eigen::Vector3d g = o.gravity;
    double least = 0;
    for (int a = 0; a < 3; ++a)
      least += std::min(0.0, g[a] * length);
    const sph::EquationOfState<double> eos{o.rho0, o.cs, 7.0};
    for (Index i = 0; i < filler.count(); ++i) {
      v.p[i] = o.rho0 * (g.dot(eigen(v.position[i])) - least);
      v.rho[i] = eos.density(v.p[i]);
    }
  }
  return c;
}

} // namespace gcsph::test
