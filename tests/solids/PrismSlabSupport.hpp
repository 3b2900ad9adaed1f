#pragma once
// Test support (tests/solids/symmetryPlanes.cmake): the settling cylinder of the paper's 3.2
// in a small slab, built in memory the way gcsphMeshSolids and gcsphFillFluid build it: a
// 12-sided prism of circumradius 2.5 delta0 along z from constant/solidsDict text, no-slip
// walls on the x and y faces, symmetry planes on the z faces, the fluid lattice carved
// delta0/2 around the prism, and the prism's surface samples less those on the symmetry
// planes (SymmetryPlaneFaces.hpp) with their body-frame X and N. The fluid and the prism's
// density are those of tutorials/settlingCylinder (rho_s / rho_f = 1.25, nu = 1e-5 m^2/s,
// cs = 1 m/s, dt = 1e-5 s, delta0 = 5e-4 m), gravity on the solid only.
#include "geometry/BoxDomain.hpp"
#include "geometry/BoxLattice.hpp"
#include "particles/ParticleStore.hpp"
#include "solids/RestingParticles.hpp"
#include "solids/FluidCarving.hpp"
#include "solids/PlacedBody.hpp"
#include "solids/SolidsDict.hpp"
#include "solids/SolidsState.hpp"
#include "solids/SymmetryPlaneFaces.hpp"
#include "solids/SymmetryPlaneImages.hpp"
#include "sph/FluidSolverSettings.hpp"

#include <Eigen/Core>
#include <sstream>
#include <string>
#include <vector>

namespace gcsph::test {

struct PrismSlab {
  double delta0 = 5e-4;
  int cellsX = 16, cellsY = 16, cellsZ = 4; // the box in delta0; the slab is cellsZ deep
  double radius = 1.25e-3;                  // circumradius, 2.5 delta0
  double length = -1;                       // the prism's length; < 0: the slab's depth (the ends on the planes)
  double density = 1250;
  bool symmetryZ = true;  // z faces symmetry (else noSlip)
  double gravity = -9.81; // along y, on the solid only
  bool planar = false;    // planarMotion (0 0 1), as the tutorials' prism
  bool images = false;    // the surface particles' mirror images beyond the planes (gcsphMeshSolids's)
};

inline geometry::BoxDomain slabDomain(const PrismSlab& o)
{
  geometry::BoxDomain d;
  d.min = Vec3d{0, 0, 0};
  d.max = Vec3d{o.cellsX * o.delta0, o.cellsY * o.delta0, o.cellsZ * o.delta0};
  for (auto& f : d.faces)
    f.type = geometry::FaceCondition::noSlip;
  if (o.symmetryZ)
    d.faces[4].type = d.faces[5].type = geometry::FaceCondition::symmetry;
  return d;
}

// constant/solidsDict of the prism at the slab's centre.
inline solids::SolidsDict slabSolidsDict(const PrismSlab& o)
{
  const double depth = o.cellsZ * o.delta0;
  std::ostringstream s;
  s.precision(17);
  s << "gravity (0 " << o.gravity << " 0);\nbodies\n{\n    cylinder\n    {\n"
    << "        shape { type prism; sides 12; radius " << o.radius << "; length " << (o.length < 0 ? depth : o.length)
    << "; axis (0 0 1); }\n"
    << "        density " << o.density << ";\n" << (o.planar ? "        planarMotion (0 0 1);\n" : "")
    << "        position (" << 0.5 * o.cellsX * o.delta0 << " " << 0.5 * o.cellsY * o.delta0 << " " << 0.5 * depth
    << ");\n    }\n}\n";
  return solids::readSolidsDict(core::Dictionary::parse(s.str(), "constant/solidsDict"), ".");
}

struct PrismSlabCase {
  particles::ParticleStore<double> store;
  std::vector<solids::BodyRecord> bodies;
  sph::FluidSolverSettings settings;
  Eigen::Vector3d gravity;
  Index surfaceParticles = 0;
};

inline PrismSlabCase buildPrismSlab(const PrismSlab& o)
{
  const geometry::BoxDomain domain = slabDomain(o);
  const solids::SolidsDict dict = slabSolidsDict(o);
  const solids::BodyDefinition& body = dict.bodies.at(0);
  PrismSlabCase c;
  c.gravity = dict.gravity;
  c.bodies.push_back(body.record());
  sph::FluidSolverSettings& s = c.settings;
  s.delta0 = o.delta0;
  s.lower = domain.min;
  s.upper = domain.max;
  s.rho0 = 1000;
  s.nu = 1e-5;
  s.cs = 1;
  s.dt = 1e-5;
  s.beta = 0.1;
  s.wallViscousTerm = sph::WallViscousTerm::fluidMean;
  for (std::size_t f = 0; f < 6; ++f) // as gcsphSolve's (SolveControl.cpp)
    s.symmetryFace[f] = domain.faces[f].type == geometry::FaceCondition::symmetry;

  const solids::PlacedBody placed(body);
  const geometry::FluidLattice lattice =
      geometry::fillFluidRegions(domain, {geometry::BoxRegion{"all", domain.min, domain.max, {}}}, o.delta0);
  const solids::FluidCarving carving = solids::carveFluid(lattice.position, {placed}, solids::fluidGap(o.delta0));
  const geometry::BoundaryLayer layer = geometry::boundaryLayer(domain, o.delta0);
  solids::SymmetryPlaneSampling surface =
      solids::withoutSymmetryPlaneFaces(placed, body.shape->sampleSurface(o.delta0), domain);
  if (o.images) { // as gcsphMeshSolids adds them (solids/SymmetryPlaneImages.hpp)
    const geometry::SurfaceSamples images =
        solids::symmetryPlaneImages(placed, body.body, surface, domain, s.support * o.delta0);
    for (std::size_t i = 0; i < images.size(); ++i)
      surface.kept.add(Eigen::Vector3d(images.position[i].x, images.position[i].y, images.position[i].z),
                       Eigen::Vector3d(images.normal[i].x, images.normal[i].y, images.normal[i].z), 0.0);
  }

  const Index nf = static_cast<Index>(lattice.position.size() - carving.removed());
  const Index nb = static_cast<Index>(layer.position.size());
  c.surfaceParticles = static_cast<Index>(surface.kept.size());
  c.store = particles::ParticleStore<double>(parallel::Backend::cpu, nf + nb + c.surfaceParticles);
  c.store.setBodyFrame(true);
  RestingParticles filler(c.store, s.rho0, o.delta0);
  for (std::size_t i = 0; i < lattice.position.size(); ++i)
    if (carving.keep[i])
      filler.add(lattice.position[i], particles::ParticleKind::fluid, Vec3d{}, 0.0, -1);
  for (std::size_t i = 0; i < layer.position.size(); ++i)
    filler.add(layer.position[i],
        layer.kind[i] == geometry::BoundarySiteKind::wall ? particles::ParticleKind::wall
                                                          : particles::ParticleKind::symmetry,
        layer.normal[i], layer.area[i], -1);
  for (std::size_t i = 0; i < surface.kept.size(); ++i) { // identity orientation: n = N, x = x_b + X
    const Eigen::Vector3d xs(surface.kept.position[i].x, surface.kept.position[i].y, surface.kept.position[i].z);
    const Eigen::Vector3d X = placed.bodyFromShape(xs);
    const Eigen::Vector3d x = placed.toWorld(xs);
    filler.add(Vec3d{x.x(), x.y(), x.z()}, particles::ParticleKind::solidSurface, surface.kept.normal[i],
                  surface.kept.area[i], 0, Vec3d{X.x(), X.y(), X.z()}, surface.kept.normal[i]);
  }
  return c;
}

} // namespace gcsph::test
