#pragma once
// Test support for the solver tests (tests/sph/solver.cmake): a box case built in memory
// as gcsphFillFluid builds it (geometry/BoxLattice.hpp), and the sorted store with its
// neighbour list, volumes and correction tensors (the state one evaluation of F sees).
#include "geometry/BoxDomain.hpp"
#include "geometry/BoxLattice.hpp"
#include "geometry/WallImages.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/DeviceMemory.hpp"
#include "parallel/Exec.hpp"
#include "particles/ParticleStore.hpp"
#include "sph/CorrectionTensors.hpp"
#include "sph/CsrNeighbourView.hpp"
#include "sph/FluidSolverSettings.hpp"
#include "sph/NeighbourSearch.hpp"
#include "sph/OperatorFields.hpp"
#include "sph/QuinticKernel.hpp"
#include "sph/TimeStepControl.hpp"

#include <memory>
#include <vector>

namespace gcsph::test {

using Store = particles::ParticleStore<double>;

inline geometry::BoxDomain boxDomain(Vec3d lower, Vec3d upper, geometry::FaceCondition all)
{
  geometry::BoxDomain d;
  d.min = lower;
  d.max = upper;
  for (auto& f : d.faces)
    f.type = all;
  return d;
}

// Fluid filling the whole box (velocity u), then the boundary layer; rho = rho0, p = 0.
// wallImageReach > 0: the layer followed by the wall sites' images within that reach beyond
// the symmetry faces, as gcsphFillFluid writes them (geometry/WallImages.hpp).
inline Store boxStore(const geometry::BoxDomain& domain, double delta0, double rho0, Vec3d u = {},
                      double wallImageReach = 0)
{
  const geometry::FluidLattice fluid =
      geometry::fillFluidRegions(domain, {geometry::BoxRegion{"all", domain.min, domain.max, u}}, delta0);
  const geometry::BoundaryLayer faces = geometry::boundaryLayer(domain, delta0);
  const geometry::BoundaryLayer layer =
      wallImageReach > 0 ? geometry::withWallImages(domain, faces, wallImageReach) : faces;
  const Index nf = static_cast<Index>(fluid.position.size());
  const Index nb = static_cast<Index>(layer.position.size());
  Store s(parallel::Backend::cpu, nf + nb);
  auto v = s.view();
  const double mass = rho0 * delta0 * delta0 * delta0;
  for (Index i = 0; i < nf + nb; ++i) {
    const bool isFluid = i < nf;
    const std::size_t k = static_cast<std::size_t>(isFluid ? i : i - nf);
    v.position[i] = isFluid ? fluid.position[k] : layer.position[k];
    v.velocity[i] = isFluid ? fluid.velocity[k] : layer.velocity[k];
    v.rho[i] = rho0;
    v.p[i] = 0;
    v.mass[i] = mass;
    v.kind[i] = isFluid ? particles::ParticleKind::fluid
                        : (layer.kind[k] == geometry::BoundarySiteKind::wall ? particles::ParticleKind::wall
                                                                             : particles::ParticleKind::symmetry);
    v.normal[i] = isFluid ? Vec3d{} : layer.normal[k];
    v.area[i] = isFluid ? 0.0 : layer.area[k];
    v.bodyId[i] = -1;
  }
  return s;
}

inline sph::PeriodicBox<double> periodicBox(const geometry::BoxDomain& domain)
{
  sph::PeriodicBox<double> box;
  box.lower = domain.min;
  box.length = domain.length();
  for (int a = 0; a < 3; ++a)
    box.periodic[a] = domain.periodic(a);
  return box;
}

inline sph::FluidSolverSettings solverSettings(const geometry::BoxDomain& domain, double delta0)
{
  sph::FluidSolverSettings s;
  s.delta0 = delta0;
  s.lower = domain.min;
  s.upper = domain.max;
  for (int a = 0; a < 3; ++a)
    s.periodic[static_cast<std::size_t>(a)] = domain.periodic(a);
  for (std::size_t f = 0; f < 6; ++f)
    s.symmetryFace[f] = domain.faces[f].type == geometry::FaceCondition::symmetry;
  return s;
}

// The lid-driven test cavity of the solver tests: no-slip walls, the lid at y = max moving
// at 1 m/s along x, symmetry z faces (periodicZ: periodic).
inline geometry::BoxDomain cavity(Vec3d upper, bool periodicZ = false)
{
  geometry::BoxDomain d = boxDomain({0, 0, 0}, upper, geometry::FaceCondition::noSlip);
  d.faces[3].type = geometry::FaceCondition::movingWall; // yMax: the lid
  d.faces[3].wallVelocity = Vec3d{1, 0, 0};
  d.faces[4].type = d.faces[5].type = periodicZ ? geometry::FaceCondition::periodic : geometry::FaceCondition::symmetry;
  return d;
}

// Its fluid: rho0 1000, nu 0.01, cs 10, shifting beta 0.01, dt from (24) with courant 0.1.
inline sph::FluidSolverSettings cavitySettings(const geometry::BoxDomain& d, double delta0)
{
  sph::FluidSolverSettings s = solverSettings(d, delta0);
  s.rho0 = 1000;
  s.nu = 0.01;
  s.cs = 10;
  s.beta = 0.01;
  // Gamma 10, not the tutorial's 1: a margin for this coarse cavity, whose lid corners the
  // mass correction (14) holds (tests/stability/RESULTS.md). With Gamma 1 the 200 steps of
  // FluidStep.CavityRunsStablyAndTheLidDrivesTheFlow pass too (checked 2026-12-17); the
  // tests' tolerances were set on runs with 10.
  s.Gamma = 10;
  s.dt = sph::timeStep({delta0, s.cs, s.nu, 0.1, 1.0});
  return s;
}

// The store sorted by cell (CPU) with its CSR list at R = 3 delta0, V = m / rho and B, Bhat.
struct PreparedParticles {
  Store store;
  std::unique_ptr<sph::NeighbourSearch<double>> search;
  sph::CsrNeighbourView<double> nv{};
  sph::QuinticKernel<double> kernel;
  parallel::DeviceArray<double> volume;
  parallel::DeviceArray<sph::SymTensor3<double>> b, bhat;
  parallel::DeviceArray<std::int32_t> flags;
  sph::CorrectionFallbacks fallbacks{};

  PreparedParticles(Store s, const sph::PeriodicBox<double>& box, double delta0)
      : store(std::move(s)),
        search(std::make_unique<sph::NeighbourSearch<double>>(parallel::Exec::cpu(), box, 3 * delta0)), kernel(delta0)
  {
    const parallel::Exec exec = parallel::Exec::cpu();
    store.reorder(exec, search->sort(store.position().cview()));
    search->buildCsr(store.position().cview());
    nv = search->csr(store.position().cview());
    updateVolumes();
  }

  void updateVolumes()
  {
    const Index n = store.size();
    volume = parallel::DeviceArray<double>(parallel::Backend::cpu, n);
    b = parallel::DeviceArray<sph::SymTensor3<double>>(parallel::Backend::cpu, n);
    bhat = parallel::DeviceArray<sph::SymTensor3<double>>(parallel::Backend::cpu, n);
    flags = parallel::DeviceArray<std::int32_t>(parallel::Backend::cpu, n);
    const auto c = store.cview();
    auto vol = volume.view();
    for (Index i = 0; i < n; ++i)
      vol[i] = c.mass[i] / c.rho[i];
    fallbacks = sph::computeCorrectionTensors<double>(parallel::Exec::cpu(), kernel, nv, volume.cview(),
                                                      sph::ParticleRange::all(n), {b.view(), bhat.view(), flags.view()},
                                                      search->workspace());
  }

  sph::OperatorFields<double> fields() const { return {volume.cview(), b.cview(), bhat.cview()}; }
};

// The phases of FluidSolver::step() after buildNeighbours() (a test that looks at or
// changes the state in between calls sortParticles() and buildNeighbours() itself).
// Templated so that this header needs no FluidSolver.hpp.
template <class Solver> void stepFromRates(Solver& solver)
{
  solver.evaluateRates();
  solver.predictorStage();
  solver.evaluateRates();
  solver.correctorStage();
  solver.shiftParticles();
  solver.guardBoxFaces();
  solver.finishStep();
}

} // namespace gcsph::test
