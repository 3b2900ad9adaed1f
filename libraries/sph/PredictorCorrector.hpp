#pragma once
// The predictor-corrector (20)-(23) (NUMERICS.md, "Time integration") on u and rho of the
// fluid particles, as local per-particle kernels; F is the right-hand side of (12)/(14)
// and (13), evaluated by the caller (FluidSolver) at the state the store holds:
//   predictor  (20): f*  = f^n + dt F(f^n)                 -> PredictorStage
//   corrector  (21): f** = f^n + dt F(f*)
//              (22): f^{n+1} = (f* + f**) / 2              -> CorrectorStage
//   positions  (23): r^{n+1} = r^n + dt u^{n+1}            -> PositionUpdate
// p follows from rho by (4) after each stage. Positions move once per step, so the
// neighbour list of the step serves both evaluations of F. Non-fluid particles are left
// untouched (their values are boundary conditions).
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/EquationOfState.hpp"

namespace gcsph::sph {

// The state of the fluid at the start of the step, f^n.
template <class Real> struct StepStartState {
  parallel::Span<const Vec3<Real>> u;
  parallel::Span<const Real> rho;
};

template <class Real> struct FluidRates {
  parallel::Span<const Vec3<Real>> dudt;
  parallel::Span<const Real> drhodt;
};

// (20): u = u^n + dt du/dt, rho = rho^n + dt drho/dt, p = p(rho).
template <class Real> struct PredictorStage {
  parallel::Span<const particles::ParticleKind> kind;
  StepStartState<Real> start;
  FluidRates<Real> rates;
  Real dt;
  EquationOfState<Real> eos;
  parallel::Span<Vec3<Real>> u;
  parallel::Span<Real> rho, p;

  GCSPH_HD void operator()(Index i) const
  {
    if (kind[i] != particles::ParticleKind::fluid)
      return;
    u[i] = start.u[i] + dt * rates.dudt[i];
    rho[i] = start.rho[i] + dt * rates.drhodt[i];
    p[i] = eos.pressure(rho[i]);
  }
};

// (21)-(22): with the store holding f* and rates = F(f*):
// f^{n+1} = (f* + f^n + dt F(f*)) / 2, p = p(rho).
template <class Real> struct CorrectorStage {
  parallel::Span<const particles::ParticleKind> kind;
  StepStartState<Real> start;
  FluidRates<Real> rates;
  Real dt;
  EquationOfState<Real> eos;
  parallel::Span<Vec3<Real>> u;
  parallel::Span<Real> rho, p;

  GCSPH_HD void operator()(Index i) const
  {
    if (kind[i] != particles::ParticleKind::fluid)
      return;
    u[i] = Real(0.5) * (u[i] + start.u[i] + dt * rates.dudt[i]);
    rho[i] = Real(0.5) * (rho[i] + start.rho[i] + dt * rates.drhodt[i]);
    p[i] = eos.pressure(rho[i]);
  }
};

// (23): r^{n+1} = r^n + dt u^{n+1}.
template <class Real> struct PositionUpdate {
  parallel::Span<const particles::ParticleKind> kind;
  parallel::Span<const Vec3<Real>> u;
  Real dt;
  parallel::Span<Vec3<Real>> position;

  GCSPH_HD void operator()(Index i) const
  {
    if (kind[i] == particles::ParticleKind::fluid)
      position[i] += dt * u[i];
  }
};

} // namespace gcsph::sph
