#pragma once
// The solid-surface particles follow their body (NUMERICS.md "Solids (2.6)", 2.5): for a
// particle of body b with body-frame position X and normal N (fixed in the body: the world
// values never drift),
//   x = x_b + R_b X,   n = R_b N,
//   u = v_b + w_b x r                              (33), r = R_b X = x - x_b,
//   du/dt = a_b + alpha_b x r + w_b x (w_b x r)     (the (du/dt)_i of (25)).
// r is formed from X, not from x - x_b, so that a position wrapped on a periodic axis
// (PeriodicBox::wrap, applied to x) never enters the velocity or the acceleration.
//
// position, normal and velocity are written for solidSurface particles only (others keep
// theirs); acceleration is written for EVERY particle, 0 where the particle is not on a solid
// (the (du/dt) of a fixed or uniformly moving wall in (25)), so that an array that is not a
// field of the store (and so is not reordered with it) is complete after each call. A
// solidSurface particle whose bodyId is not a body of the table is left alone (its
// acceleration 0): checkBodyIds reports such particles.
#include "parallel/Exec.hpp"
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "solids/BodyKinematics.hpp"
#include "sph/PeriodicBox.hpp"

#include <cstdint>

namespace gcsph::solids {

template <class Real> struct SolidSurfaceInputs {
  parallel::Span<const particles::ParticleKind> kind{};
  parallel::Span<const std::int32_t> bodyId{};
  parallel::Span<const Vec3<Real>> bodyPosition{};  // X, body frame
  parallel::Span<const Vec3<Real>> bodyNormal{};    // N, body frame, unit, out of the solid
};

template <class Real> struct SolidSurfaceOutputs {
  parallel::Span<Vec3<Real>> position{};
  parallel::Span<Vec3<Real>> normal{};
  parallel::Span<Vec3<Real>> velocity{};
  parallel::Span<Vec3<Real>> acceleration{};  // every particle
};

template <class Real> struct SolidSurfaceKinematics {
  parallel::Span<const BodyKinematics<Real>> bodies;
  SolidSurfaceInputs<Real> in;
  SolidSurfaceOutputs<Real> out;
  sph::PeriodicBox<Real> box;

  GCSPH_HD void operator()(Index i) const
  {
    const std::int32_t b = in.bodyId[i];
    if (in.kind[i] != particles::ParticleKind::solidSurface || b < 0 || b >= bodies.size()) {
      out.acceleration[i] = Vec3<Real>{};
      return;
    }
    const BodyKinematics<Real> body = bodies[b];
    const Vec3<Real> r = body.rotate(in.bodyPosition[i]);
    out.position[i] = box.wrap(body.position + r);
    out.normal[i] = body.rotate(in.bodyNormal[i]);
    out.velocity[i] = body.velocity + cross(body.angularVelocity, r);
    out.acceleration[i] = body.acceleration + cross(body.angularAcceleration, r) +
                          cross(body.angularVelocity, cross(body.angularVelocity, r));
  }
};

// Runs SolidSurfaceKinematics over the n particles (all spans in exec's memory space, n
// entries each; bodies from BodyKinematicsTable::view()). Non-periodic box: nothing wrapped.
template <class Real>
void solidSurfaceKinematics(const parallel::Exec& exec, Index n, parallel::Span<const BodyKinematics<Real>> bodies,
                            const SolidSurfaceInputs<Real>& in, const SolidSurfaceOutputs<Real>& out,
                            const sph::PeriodicBox<Real>& box = {});

// Throws core::Error when a solidSurface particle has a bodyId outside [0, bodyCount), naming
// how many and the first (its index in the given order), or another particle has one other
// than -1. Once after reading the particles: the ids never change, only their order.
void checkBodyIds(const parallel::Exec& exec, parallel::Span<const particles::ParticleKind> kind,
                  parallel::Span<const std::int32_t> bodyId, Index bodyCount);

extern template void solidSurfaceKinematics<float>(const parallel::Exec&, Index,
                                                   parallel::Span<const BodyKinematics<float>>,
                                                   const SolidSurfaceInputs<float>&, const SolidSurfaceOutputs<float>&,
                                                   const sph::PeriodicBox<float>&);
extern template void solidSurfaceKinematics<double>(const parallel::Exec&, Index,
                                                    parallel::Span<const BodyKinematics<double>>,
                                                    const SolidSurfaceInputs<double>&,
                                                    const SolidSurfaceOutputs<double>&, const sph::PeriodicBox<double>&);

}  // namespace gcsph::solids
