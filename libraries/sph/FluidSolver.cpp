// FluidSolver<Real>: one time step of the fluid (FluidSolver.hpp). A KERNEL_SOURCE: every
// kernel below runs on the CPU (OpenMP) or, compiled by nvcc, on the GPU.
#include "sph/FluidSolver.hpp"

#include "core/Error.hpp"
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceMemory.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/Reduce.hpp"
#include "sph/BoundaryValues.hpp"
#include "sph/ContinuityRate.hpp"
#include "sph/CorrectionVelocityPass.hpp"
#include "sph/FluidStepGuard.hpp"
#include "sph/MomentumRate.hpp"
#include "sph/PredictorCorrector.hpp"
#include "sph/PressureGradient.hpp"
#include "sph/Shifting.hpp"
#include "sph/VelocityDerivatives.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace gcsph::sph {

namespace {

using particles::ParticleKind;

template <class Real> struct VolumeKernel {
  parallel::Span<const Real> mass, rho;
  parallel::Span<Real> volume;
  GCSPH_HD void operator()(Index i) const { volume[i] = mass[i] / rho[i]; }
};

// Commits the Jacobi sweep of the boundary conditions: p of wall, solid-surface and
// symmetry particles from (25)/(27), u of symmetry particles from (27), rho from the
// inverse of (4).
template <class Real> struct ApplyBoundaryValues {
  parallel::Span<const ParticleKind> kind;
  parallel::Span<const Real> pNew;
  parallel::Span<const Vec3<Real>> uNew;
  EquationOfState<Real> eos;
  parallel::Span<Real> p, rho;
  parallel::Span<Vec3<Real>> u;
  GCSPH_HD void operator()(Index i) const
  {
    const ParticleKind k = kind[i];
    if (k == ParticleKind::fluid)
      return;
    p[i] = pNew[i];
    rho[i] = eos.density(pNew[i]);
    if (k == ParticleKind::symmetry)
      u[i] = uNew[i];
  }
};

template <class Real> struct FluidSpeed {
  parallel::Span<const ParticleKind> kind;
  parallel::Span<const Vec3<Real>> u;
  GCSPH_HD Real operator()(Index i) const { return kind[i] == ParticleKind::fluid ? norm(u[i]) : Real(0); }
};

struct CountInt {
  parallel::Span<const std::int32_t> v;
  GCSPH_HD Index operator()(Index i) const { return v[i]; }
};

// Particles whose flags have `bit` set (bit 0: any non-zero value), covered ones left out.
struct CountUncoveredFlag {
  parallel::Span<const std::int32_t> flags, covered;
  std::int32_t bit;
  parallel::Span<const Index> mirrorPartner; // empty: none; an image (partner >= 0) does not count
  GCSPH_HD Index operator()(Index i) const
  {
    if (coveredAt(covered, i) || (mirrorPartner.size() > 0 && mirrorPartner[i] >= 0))
      return 0;
    return (bit == 0 ? flags[i] != 0 : (flags[i] & bit) != 0) ? 1 : 0;
  }
};

// Over the fluid particles (the store is in cell order, fluid and boundary mixed): a
// boundary particle gives the reduction's neutral value.
template <class Real> struct KineticEnergy {
  parallel::Span<const ParticleKind> kind;
  parallel::Span<const Real> mass;
  parallel::Span<const Vec3<Real>> u;
  GCSPH_HD double operator()(Index i) const
  {
    if (kind[i] != ParticleKind::fluid)
      return 0.0;
    return 0.5 * static_cast<double>(mass[i]) * static_cast<double>(norm2(u[i]));
  }
};
template <class Real> struct Speed {
  parallel::Span<const ParticleKind> kind;
  parallel::Span<const Vec3<Real>> u;
  GCSPH_HD double operator()(Index i) const
  {
    return kind[i] == ParticleKind::fluid ? static_cast<double>(norm(u[i])) : 0.0;
  }
};
template <class Real> struct DensityRatio {
  parallel::Span<const ParticleKind> kind;
  parallel::Span<const Real> rho;
  double invRho0;
  double otherwise;  // +inf for a minimum, -inf for a maximum
  GCSPH_HD double operator()(Index i) const
  {
    return kind[i] == ParticleKind::fluid ? static_cast<double>(rho[i]) * invRho0 : otherwise;
  }
};
// m_i or m_i / rho_i of a fluid particle (0 for the others): the fluid's mass and volume.
template <class Real> struct FluidMassOrVolume {
  parallel::Span<const ParticleKind> kind;
  parallel::Span<const Real> mass;
  parallel::Span<const Real> rho;
  bool volume;
  GCSPH_HD double operator()(Index i) const
  {
    if (kind[i] != ParticleKind::fluid)
      return 0.0;
    const double m = static_cast<double>(mass[i]);
    return volume ? m / static_cast<double>(rho[i]) : m;
  }
};
// max(|rho/rho0 - 1| / limit, |u| / cs), +inf for NaN anywhere in the particle's state;
// 0 for a boundary particle.
template <class Real> struct Severity {
  parallel::Span<const ParticleKind> kind;
  parallel::Span<const Real> rho, p;
  parallel::Span<const Vec3<Real>> u, x;
  double invRho0, invLimit, invCs;
  GCSPH_HD double operator()(Index i) const
  {
    if (kind[i] != ParticleKind::fluid)
      return 0.0;
    const double d = std::fabs(static_cast<double>(rho[i]) * invRho0 - 1.0) * invLimit;
    const double s = static_cast<double>(norm(u[i])) * invCs;
    const double sum = static_cast<double>(rho[i]) + static_cast<double>(p[i]) +
                       static_cast<double>(u[i].x + u[i].y + u[i].z) + static_cast<double>(x[i].x + x[i].y + x[i].z);
    if (!(sum == sum))
      return std::numeric_limits<double>::infinity();
    return d > s ? d : s;
  }
};

// Boundary particles: 2 where p from (25)/(27) is at or below the tensile limit of (4)
// (EquationOfState::tensileLimit), where the inverse of (4) clamps rho to 0; 0 otherwise
// (and for fluid particles).
// A covered symmetry particle (covered: empty or 1 where covered) is never flagged: its
// values are its body surface's, whose particle is checked itself.
template <class Real> struct BoundaryCavitation {
  parallel::Span<const ParticleKind> kind;
  parallel::Span<const Real> p;
  parallel::Span<const std::int32_t> covered;
  double pMin;
  GCSPH_HD double operator()(Index i) const
  {
    if (coveredAt(covered, i))
      return 0.0;
    return kind[i] != ParticleKind::fluid && static_cast<double>(p[i]) <= pMin ? 2.0 : 0.0;
  }
};

// What the stability check reduces, in one pass (one host round trip per step): the
// Severity of a fluid particle, the BoundaryCavitation flag of a boundary one; above 1
// means stop.
template <class Real> struct StabilityMeasure {
  Severity<Real> fluid;
  BoundaryCavitation<Real> boundary;
  GCSPH_HD double operator()(Index i) const
  {
    return fluid.kind[i] == ParticleKind::fluid ? fluid(i) : boundary(i);
  }
};

template <class T>
void copyArray(const parallel::Exec& exec, parallel::DeviceArray<T>& dst, const parallel::DeviceArray<T>& src)
{
  dst.resize(src.size());
  parallel::copyBytes(exec.backend, dst.data(), exec.backend, src.data(), src.bytes());
}

void checkSettings(const FluidSolverSettings& s)
{
  const auto need = [](bool ok, const std::string& what) {
    if (!ok)
      throw core::Error("fluid solver: " + what);
  };
  need(s.delta0 > 0, "delta0 must be positive");
  need(s.support > 0, "support must be positive");
  need(s.rho0 > 0, "rho0 must be positive");
  need(s.nu >= 0, "nu must not be negative");
  need(s.cs > 0, "cs must be positive");
  need(s.gamma >= 1, "gamma must be at least 1");
  need(s.Gamma >= 0, "massCorrection/Gamma must not be negative");
  need(s.beta >= 0, "shifting/beta must not be negative");
  need(s.dt > 0 && std::isfinite(s.dt), "the time step must be positive");
  need(s.densityLimit > 0, "the density limit must be positive");
  for (int a = 0; a < 3; ++a)
    need(s.upper[a] > s.lower[a], "the domain box must have min < max on every axis");
}

template <class Real> PeriodicBox<Real> makeBox(const FluidSolverSettings& s)
{
  PeriodicBox<Real> box;
  box.lower = s.lower.cast<Real>();
  box.length = (s.upper - s.lower).cast<Real>();
  for (int a = 0; a < 3; ++a)
    box.periodic[a] = s.periodic[static_cast<std::size_t>(a)];
  return box;
}

} // namespace

template <class Real>
FluidSolver<Real>::FluidSolver(const parallel::Exec& exec, const FluidSolverSettings& settings, const Store& particles)
    : exec_(exec), settings_((checkSettings(settings), settings)),
      store_(particles, exec.backend), eos_{static_cast<Real>(settings.rho0), static_cast<Real>(settings.cs),
                                            static_cast<Real>(settings.gamma)},
      kernel_(static_cast<Real>(settings.support * settings.delta0) / QuinticKernel<Real>::kappa),
      box_(makeBox<Real>(settings)),
      search_(exec, box_, static_cast<Real>((settings.support + settings.neighbourListSkin) * settings.delta0), Real(0),
              settings.neighbourCellsPerSupport,
              settings.neighbourListLayout.value_or(defaultNeighbourListLayout(exec.backend))),
      ws_(exec.backend), timer_(exec, settings.profile)
{
  const Index n = store_.size();
  for (auto* a : {&volume_, &rho0_, &drhodt_, &pNew_, &l1_})
    *a = Array<Real>(exec_.backend, n);
  for (auto* a : {&u0_, &dudt_, &lapU_, &gradP_, &accel_, &uNew_, &shift_})
    *a = Array<Vec3<Real>>(exec_.backend, n);
  gradU_ = Array<Mat3<Real>>(exec_.backend, n);
  b_ = Array<SymTensor3<Real>>(exec_.backend, n);
  bhat_ = Array<SymTensor3<Real>>(exec_.backend, n);
  for (auto* a : {&flags_, &boundaryFellBack_, &intervened_}) {
    *a = Array<std::int32_t>(exec_.backend, n);
    a->zero();  // no fallbacks to report before the first evaluation
  }
  const auto kinds = store_.kind().toHost();
  for (const auto k : kinds)
    nFluid_ += k == ParticleKind::fluid ? 1 : 0;
  // Boundary particles beyond a symmetry face (mirror images, MirrorPartners.hpp): each
  // takes its partner's values; the map is made with every list.
  const MirrorPlanes<Real> planes = mirrorPlanes({});
  if (planes.count > 0) {
    const auto positions = store_.position().toHost();
    bool beyond = false;
    for (std::size_t i = 0; i < positions.size() && !beyond; ++i) {
      Vec3<Real> y = positions[i];
      beyond = mayHaveMirrorPartner(kinds[i]) && planes.reflectIntoTheBox(y, mirrorTolerance());
    }
    if (beyond) {
      mirrorPartner_ = Array<Index>(exec_.backend, n);
      mirrorFlips_ = Array<std::int32_t>(exec_.backend, n);
    }
  }
  // A list with a skin is rebuilt before any particle has moved half of it (a margin of
  // 1e-3 of the skin for the rounding of the distances against R + s and R).
  halfSkin_ = static_cast<Real>(0.5 * settings.neighbourListSkin * settings.delta0 * (1 - 1e-3));
}

template <class Real> void FluidSolver<Real>::evaluateRates()
{
  // With symmetryPlanes mirror the sums of every particle but the symmetry layer run over the
  // mirrored domain (MirroredNeighbourView.hpp); the boundary values (25), (27) over the list
  // as it is, with their own images of the fluid (BoundaryValues.hpp).
  const MirrorPlanes<Real> planes = mirrorPlanes(store_.position().cview());
  const bool mirrored = settings_.mirrorSymmetryPlanes && planes.count > 0;
  const Real reach = static_cast<Real>(settings_.support * settings_.delta0);
  const auto mirror = [&](const auto& v) {
    return MirroredNeighbourView<Real, std::decay_t<decltype(v)>>{v, store_.kind().cview(), planes, reach,
                                                                  mirrorTolerance()};
  };
  if (nonPeriodicPath()) {
    if (mirrored)
      evaluateRatesOn(mirror(nv_.withoutPeriodicAxes()));
    else
      evaluateRatesOn(nv_.withoutPeriodicAxes());
  } else if (mirrored) {
    evaluateRatesOn(mirror(nv_));
  } else {
    evaluateRatesOn(nv_);
  }
}

template <class Real> template <class NV> void FluidSolver<Real>::evaluateRatesOn(const NV& nv)
{
  const Index n = store_.size();
  const ParticleRange all = ParticleRange::all(n);
  auto v = store_.view();
  const auto c = store_.cview();
  // B, Bhat recomputed per stage: positions are those of the step, but V = m / rho changes;
  // or, with correctionsPerStep, at the step's first evaluation only, V with them
  // (FluidSolverSettings.hpp). grad^c u and lap^c u in one pass after B's, or inside it.
  const bool buildCorrections = !(settings_.correctionsPerStep && correctionsOfThisStep_);
  correctionsOfThisStep_ = true;
  const CorrectionOutput<Real> correction{b_.view(), bhat_.view(), flags_.view()};
  const VelocityDerivativesOutput<Real> velocity{gradU_.view(), lapU_.view()};
  const OperatorFields<Real> fields{volume_.cview(), b_.cview(), bhat_.cview()};
  if (buildCorrections) {
    timer_.mark("volume");
    parallel::parallelFor(exec_, n, VolumeKernel<Real>{c.mass, c.rho, volume_.view()});
  }
  if (buildCorrections && settings_.velocityInCorrectionPass) {
    timer_.mark("correction B, Bhat (10)-(11) + grad u, lap u");
    runCorrectionWithVelocity<Real>(exec_, kernel_, nv, volume_.cview(), all, correction, c.velocity, velocity,
                                    settings_.correction);
  } else {
    if (buildCorrections) {
      timer_.mark("correction B, Bhat (10)-(11)");
      runCorrectionTensors<Real>(exec_, kernel_, nv, volume_.cview(), all, correction, settings_.correction);
    }
    timer_.mark("grad u + lap u (12), (13)");
    velocityDerivatives<Real>(exec_, kernel_, nv, fields, c.velocity, all, velocity);
  }

  // Boundary values from the fluid side (FluidSideCorrection.hpp): (25) and (27) over fluid
  // neighbours only, accumulating the fluid-side B they need, in one pass (BoundaryValues.hpp).
  const Real nu = static_cast<Real>(settings_.nu);
  const Vec3<Real> g = settings_.gFluid.cast<Real>();
  const Real minEigenRatioB = static_cast<Real>(settings_.correction.minEigenRatioB);
  timer_.mark("wall (25) + symmetry (27)");
  parallel::fill(exec_, boundaryFellBack_.view(), std::int32_t(0));
  boundaryValues<Real>(exec_, kernel_, unmirrored(nv), volume_.cview(),
                       WallPressureInputs<Real>{c.kind, c.normal, c.rho, c.p, lapU_.cview(), wallAccel_.cview(), nu, g,
                                                minEigenRatioB, settings_.wallViscousTerm},
                       SymmetryBoundaryInputs<Real>{c.kind, c.normal, c.p, c.velocity, minEigenRatioB, c.rho, g, covered_.cview()}, all,
                       WallPressureOutput<Real>{pNew_.view(), boundaryFellBack_.view()},
                       SymmetryBoundaryOutput<Real>{pNew_.view(), uNew_.view(), boundaryFellBack_.view()},
                       mirrorPlanes(c.position));
  timer_.mark("boundary apply, count");
  parallel::parallelFor(exec_, n,
                        ApplyBoundaryValues<Real>{c.kind, pNew_.cview(), uNew_.cview(), eos_, v.p, v.rho, v.velocity});
  if (mirrorPartner_.size() > 0)
    parallel::parallelFor(exec_, n,
                          CopyFromMirrorPartner<Real>{mirrorPartner_.cview(), v.p, v.rho, boundaryFellBack_.view()});

  // grad^c p, a = grad^c p / rho and L1 of (14) in one pass; then L2 of (14), which needs a
  // of every neighbour, and d rho / dt (ContinuityRate.hpp).
  const Real Gamma = static_cast<Real>(settings_.Gamma);
  timer_.mark("grad p, a, L1 (14)");
  pressureGradient<Real>(exec_, kernel_, nv, fields, PressureGradientInputs<Real>{c.kind, c.rho, c.p, Gamma != Real(0)},
                         all, PressureGradientOutput<Real>{gradP_.view(), accel_.view(), l1_.view()});
  if (mirrorPartner_.size() > 0 && Gamma != Real(0))  // L2 reads a at every neighbour, images too
    parallel::parallelFor(exec_, n,
                          CopyMirroredAcceleration<Real>{mirrorPartner_.cview(), mirrorFlips_.cview(), accel_.view()});
  timer_.mark("continuity (12)/(14): L2");
  continuityRate<Real>(exec_, kernel_, nv, fields,
                       ContinuityRateInputs<Real>{c.kind, c.rho, gradU_.cview(), accel_.cview(), l1_.cview(), Gamma,
                                                  static_cast<Real>(settings_.dt)},
                       all, drhodt_.view());
  timer_.mark("momentum (13)");
  parallel::parallelFor(exec_, n, MomentumRate<Real>{c.kind, accel_.cview(), lapU_.cview(), nu, g, dudt_.view()});
}

// At the first list: every boundary particle beyond a symmetry face found its partner (an
// image without one would keep its own (25), summed over a cut support: MirrorPartners.hpp).
// The partners of rigid images stay found (they move as the partners do).
template <class Real> void FluidSolver<Real>::checkMirrorPartners() const
{
  const auto partner = mirrorPartner_.toHost();
  const auto kinds = store_.kind().toHost();
  const auto positions = store_.position().toHost();
  const MirrorPlanes<Real> planes = mirrorPlanes({});
  for (std::size_t i = 0; i < partner.size(); ++i) {
    Vec3<Real> y = positions[i];
    if (partner[i] >= 0 || !mayHaveMirrorPartner(kinds[i]) || !planes.reflectIntoTheBox(y, mirrorTolerance()))
      continue;
    const char* kind = kinds[i] == ParticleKind::wall ? "wall" : "solidSurface";
    std::ostringstream os;
    os << "fluid solver: the " << kind << " particle at (" << positions[i].x << " "
       << positions[i].y << " " << positions[i].z << ") lies beyond a symmetry face of the box, but no "
       << kind << " particle lies at its mirror image (" << y.x << " " << y.y << " " << y.z
       << ") within " << mirrorTolerance()
       << ": a particle beyond a symmetry face must be the image of one inside (gcsphFillFluid and gcsphMeshSolids "
          "make them); re-run them with the case's current system/particleDict, system/sphSchemes and "
          "constant/boundaryConditions";
    throw core::Error(os.str());
  }
}

template <class Real>
MirrorPlanes<Real> FluidSolver<Real>::mirrorPlanes(parallel::Span<const Vec3<Real>> positions) const
{
  MirrorPlanes<Real> m = mirrorPlanesOf<Real>(settings_.symmetryFace, settings_.lower, settings_.upper);
  m.positions = positions;
  return m;
}

template <class Real> void FluidSolver<Real>::useWallAcceleration()
{
  wallAccel_ = Array<Vec3<Real>>(exec_.backend, store_.size());
  wallAccel_.zero();
}

template <class Real> void FluidSolver<Real>::useCoveredMask()
{
  covered_ = Array<std::int32_t>(exec_.backend, store_.size());
  covered_.zero();
}

template <class Real> void FluidSolver<Real>::step()
{
  sortParticles();
  buildNeighbours();
  evaluateRates();
  predictorStage();
  evaluateRates();
  correctorStage();
  shiftParticles();
  guardBoxFaces();
  finishStep();
}

template <class Real> void FluidSolver<Real>::sortParticles()
{
  relist_ = !listValid_ || !(settings_.neighbourListSkin > 0);
  if (!relist_) {
    timer_.mark("neighbour list: motion since the build");
    relist_ = !(search_.maxDisplacementSinceSort(store_.position().cview()) <= halfSkin_);
  }
  if (!relist_)
    return;  // the list, and so the order, of the last sort serve this step too
  // Fluid first within each cell, in one sort (FluidSolver.hpp, step 1; SortByCell.hpp).
  timer_.mark("sort by cell");
  store_.reorder(exec_, search_.sort(store_.position().cview(), store_.kind().cview()));
}

template <class Real> void FluidSolver<Real>::buildNeighbours()
{
  if (relist_) {
    timer_.mark("neighbour list (CSR)");
    const auto positions = store_.position().cview();
    search_.buildCsr(positions, settings_.specialisedKernels);
    nv_ = search_.csr(positions);
    if (settings_.neighbourListSkin > 0) {  // built for R + s: the passes keep the pairs within R
      const Real r = static_cast<Real>(settings_.support * settings_.delta0);
      nv_.cutoff2 = r * r;
    }
    listValid_ = true;
    ++listBuilds_;
    if (mirrorPartner_.size() > 0) {
      timer_.mark("mirror partners");
      const CellWalkView<Real> cells = search_.cellWalk(positions);
      parallel::parallelFor(exec_, store_.size(),
                            FindMirrorPartner<Real>{store_.kind().cview(), mirrorPlanes(positions), cells.grid,
                                                    cells.cellStart, mirrorTolerance(), mirrorPartner_.view(),
                                                    mirrorFlips_.view()});
      if (listBuilds_ == 1)
        checkMirrorPartners();
    }
  }
  correctionsOfThisStep_ = false;  // the step's first evaluation of F builds B, Bhat and V
  timer_.mark("integration");
  copyArray(exec_, u0_, store_.velocity());
  copyArray(exec_, rho0_, store_.rho());
}

template <class Real> void FluidSolver<Real>::predictorStage()
{
  const Index n = store_.size();
  auto v = store_.view();
  const auto c = store_.cview();
  timer_.mark("integration");
  parallel::parallelFor(exec_, n,
                        PredictorStage<Real>{c.kind, StepStartState<Real>{u0_.cview(), rho0_.cview()},
                                             FluidRates<Real>{dudt_.cview(), drhodt_.cview()},
                                             static_cast<Real>(settings_.dt), eos_, v.velocity, v.rho, v.p});
}

template <class Real> void FluidSolver<Real>::correctorStage()
{
  const Index n = store_.size();
  const Real dt = static_cast<Real>(settings_.dt);
  auto v = store_.view();
  const auto c = store_.cview();
  timer_.mark("integration");
  parallel::parallelFor(exec_, n,
                        CorrectorStage<Real>{c.kind, StepStartState<Real>{u0_.cview(), rho0_.cview()},
                                             FluidRates<Real>{dudt_.cview(), drhodt_.cview()}, dt, eos_, v.velocity,
                                             v.rho, v.p});
  parallel::parallelFor(exec_, n, PositionUpdate<Real>{c.kind, c.velocity, dt, v.position});
}

template <class Real> void FluidSolver<Real>::shiftParticles()
{
  if (!(settings_.beta > 0))
    return;
  if (nonPeriodicPath())
    shiftParticlesOn(nv_.withoutPeriodicAxes());
  else
    shiftParticlesOn(nv_);
}

template <class Real> template <class NV> void FluidSolver<Real>::shiftParticlesOn(const NV& nv)
{
  const Index n = store_.size();
  const Real dt = static_cast<Real>(settings_.dt);
  auto v = store_.view();
  const auto c = store_.cview();
  timer_.mark("shifting (17)-(19)");
  const Real uMax = parallel::reduceMax<Real>(exec_, n, FluidSpeed<Real>{c.kind, c.velocity}, ws_);
  const ShiftingInputs<Real> in{c.kind,
                                c.normal,
                                static_cast<Real>(settings_.support * settings_.delta0),
                                static_cast<Real>(settings_.delta0),
                                static_cast<Real>(settings_.beta) * uMax * dt,
                                settings_.shiftMirror ? static_cast<Real>(settings_.delta0 / 2) : Real(INFINITY),
                                settings_.shiftMirror,
                                box_};
  // The step's list at the moved positions (nv_ reads the store's positions): direct pairs
  // and mirror images in one walk of it (Shifting.hpp says why that finds every image).
  parallel::parallelFor(exec_, n, ShiftingDisplacement<Real, NV>{nv, in, shift_.view()});
  parallel::parallelFor(exec_, n,
                        ShiftingApply<Real>{c.kind, shift_.cview(), gradU_.cview(), gradP_.cview(), eos_, v.position,
                                            v.velocity, v.rho, v.p});
}

template <class Real> void FluidSolver<Real>::guardBoxFaces()
{
  const Index n = store_.size();
  auto v = store_.view();
  const auto c = store_.cview();
  timer_.mark("guard");
  parallel::parallelFor(exec_, n,
                        FluidStepGuard<Real>{c.kind, box_, static_cast<Real>(settings_.delta0 / 4), v.position,
                                             v.velocity, intervened_.view()});
}

template <class Real> void FluidSolver<Real>::finishStep()
{
  timer_.finish();
}

template <class Real> std::optional<FluidSolverInstability> FluidSolver<Real>::checkStability()
{
  const parallel::StageTimer::Scope stage(timer_, "stability check");
  const auto c = store_.cview();
  // Boundary particles first: a wall pressure past the tensile limit of (4) gives the wall
  // rho = 0, hence an infinite volume m / rho, and the NaN that follows reaches the fluid
  // within the step; name the cause, not where the NaN went. (Their density range is not
  // checked: it follows their pressure.)
  const Index n = store_.size();
  const double pMin = static_cast<double>(eos_.tensileLimit());
  const Severity<Real> sev{c.kind, c.rho, c.p, c.velocity, c.position, 1.0 / settings_.rho0,
                           1.0 / settings_.densityLimit, 1.0 / settings_.cs};
  const BoundaryCavitation<Real> cavitation{c.kind, c.p, covered_.cview(), pMin};
  if (!(parallel::reduceMax<double>(exec_, n, StabilityMeasure<Real>{sev, cavitation}, ws_) > 1.0))
    return std::nullopt;
  // Find the cause on the host (rare: the run is about to stop).
  const Store host(store_, parallel::Backend::cpu);
  const auto h = host.cview();
  const std::vector<std::int32_t> hostCovered = covered_.toHost();
  const parallel::Span<const std::int32_t> hc{hostCovered.data(), static_cast<Index>(hostCovered.size())};
  // The boundary particle of lowest pressure (NaN and covered ones aside): it cavitates if any does.
  Index lowest = -1;
  for (Index i = 0; i < n; ++i)
    if (h.kind[i] != ParticleKind::fluid && !std::isnan(static_cast<double>(h.p[i])) &&
        !coveredAt(hc, i) && (lowest < 0 || h.p[i] < h.p[lowest]))
      lowest = i;
  if (lowest >= 0 && BoundaryCavitation<Real>{h.kind, h.p, hc, pMin}(lowest) > 1.0) {
    const Index wi = lowest;
    FluidSolverInstability r;
    r.reason = "cavitation";
    r.kind = "boundary";
    r.particle = wi;
    r.value = static_cast<double>(h.p[wi]);
    r.x = static_cast<double>(h.position[wi].x);
    r.y = static_cast<double>(h.position[wi].y);
    r.z = static_cast<double>(h.position[wi].z);
    return r;
  }
  const Severity<Real> hs{h.kind, h.rho, h.p, h.velocity, h.position, sev.invRho0, sev.invLimit, sev.invCs};
  Index wi = 0;
  double wv = -1;
  for (Index i = 0; i < n; ++i) {
    if (h.kind[i] != ParticleKind::fluid)
      continue;
    const double s = hs(i);
    if (s > wv) {
      wv = s;
      wi = i;
    }
  }
  FluidSolverInstability r;
  r.particle = wi;
  const double dRho = std::fabs(static_cast<double>(h.rho[wi]) / settings_.rho0 - 1.0);
  const double speed = static_cast<double>(norm(h.velocity[wi]));
  if (std::isinf(wv) || !std::isfinite(dRho) || !std::isfinite(speed)) {
    r.reason = "NaN";
    r.value = std::numeric_limits<double>::quiet_NaN();
  } else if (dRho / settings_.densityLimit >= speed / settings_.cs) {
    r.reason = "density";
    r.value = dRho;
  } else {
    r.reason = "speed";
    r.value = speed;
  }
  r.x = static_cast<double>(h.position[wi].x);
  r.y = static_cast<double>(h.position[wi].y);
  r.z = static_cast<double>(h.position[wi].z);
  return r;
}

template <class Real> FluidSolverDiagnostics FluidSolver<Real>::diagnostics()
{
  const parallel::StageTimer::Scope stage(timer_, "diagnostics");
  const auto c = store_.cview();
  FluidSolverDiagnostics d;
  const Index n = store_.size();
  d.kineticEnergy = parallel::reduceSum<double>(exec_, n, KineticEnergy<Real>{c.kind, c.mass, c.velocity}, ws_);
  d.maxSpeed = nFluid_ > 0 ? parallel::reduceMax<double>(exec_, n, Speed<Real>{c.kind, c.velocity}, ws_) : 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  d.minDensityRatio =
      nFluid_ > 0 ? parallel::reduceMin<double>(exec_, n, DensityRatio<Real>{c.kind, c.rho, 1.0 / settings_.rho0, inf}, ws_)
                  : 1.0;
  d.maxDensityRatio =
      nFluid_ > 0 ? parallel::reduceMax<double>(exec_, n, DensityRatio<Real>{c.kind, c.rho, 1.0 / settings_.rho0, -inf}, ws_)
                  : 1.0;
  if (nFluid_ > 0) {
    const double mass = parallel::reduceSum<double>(exec_, n, FluidMassOrVolume<Real>{c.kind, c.mass, c.rho, false}, ws_);
    const double volume = parallel::reduceSum<double>(exec_, n, FluidMassOrVolume<Real>{c.kind, c.mass, c.rho, true}, ws_);
    d.meanDensityRatio = mass / (settings_.rho0 * volume);
  }
  // The fallbacks of the last evaluation of F, counted from its flags now (not at every
  // stage: no host round trip there).
  // Covered symmetry particles stand for the solid (their values are its surface's), and
  // mirror images beyond the symmetry planes take their partners' (MirrorPartners.hpp):
  // their own corrections and (25), (27) do not count (an image far beyond a plane has few
  // neighbours: 168 B fallbacks among the 624 wall images of settlingCylinder -quick).
  const auto cov = covered_.cview();
  const auto partner = mirrorPartner_.cview();
  d.fallbacksB = parallel::reduceSum<Index>(exec_, n, CountUncoveredFlag{flags_.cview(), cov, fallbackFlagB, partner}, ws_);
  d.fallbacksBhat =
      parallel::reduceSum<Index>(exec_, n, CountUncoveredFlag{flags_.cview(), cov, fallbackFlagBhat, partner}, ws_);
  d.boundaryFallbacks =
      parallel::reduceSum<Index>(exec_, n, CountUncoveredFlag{boundaryFellBack_.cview(), cov, 0, partner}, ws_);
  if (cov.size() > 0)
    d.coveredSymmetry = parallel::reduceSum<Index>(exec_, n, CountInt{cov}, ws_);
  // Each slot of intervened_ adds up the interventions of whatever particle sat there (the
  // array is not reordered with the store): their sum is the run's count.
  d.guardInterventions = parallel::reduceSum<long long>(exec_, n, CountInt{intervened_.cview()}, ws_);
  return d;
}

template class FluidSolver<float>;
template class FluidSolver<double>;

} // namespace gcsph::sph
