#pragma once
// The hydrodynamic force and moment on the bodies, (31)-(32) (NUMERICS.md "Solids (2.6)"):
//   t_i = -p_i n_i + mu_i (grad^c u_i + grad^c u_i^T) n_i,   mu_i = rho_i nu,
//   F_d = sum_i t_i dS_i,   M_d = sum_i (r_i - r_cg) x t_i dS_i
// over each body's solidSurface particles, split into the pressure part (-p n) and the
// viscous part. n_i points out of the solid into the fluid, so -p n pushes the body
// inward. grad^c u is sph's (grad^c u)_ab = d u_b / d x_a (Mat3.hpp); the strain-rate
// term is symmetric, (G + G^T) n = G n + G^T n, so the convention does not change it.
// Each particle's contribution is formed in double (r_i - r_cg too, by minimum image on
// periodic axes) and the per-body sums are a deterministic segmented reduction in double
// (parallel::SumByKey): about one pass over the particles whatever the number of bodies.
#include "parallel/Exec.hpp"
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/SumByKey.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/Mat3.hpp"
#include "sph/PeriodicBox.hpp"

#include <cstdint>

namespace gcsph::solids {

// One body's (31)-(32), world frame, moments about the body's centre.
struct BodyLoadSums {
  Vec3d pressureForce{};
  Vec3d viscousForce{};
  Vec3d pressureMoment{};
  Vec3d viscousMoment{};
};

GCSPH_HD constexpr BodyLoadSums operator+(const BodyLoadSums& a, const BodyLoadSums& b)
{
  return BodyLoadSums{a.pressureForce + b.pressureForce, a.viscousForce + b.viscousForce,
                      a.pressureMoment + b.pressureMoment, a.viscousMoment + b.viscousMoment};
}

template <class Real> struct SurfaceTractionInputs {
  parallel::Span<const particles::ParticleKind> kind{};
  parallel::Span<const std::int32_t> bodyId{};
  parallel::Span<const Vec3<Real>> position{};
  parallel::Span<const Vec3<Real>> normal{};  // unit, out of the solid
  parallel::Span<const Real> area{};          // dS_i
  parallel::Span<const Real> p{};
  parallel::Span<const Real> rho{};
  parallel::Span<const sph::Mat3<Real>> gradU{};  // grad^c u of every particle
  Real nu = Real(0);
};

// The contribution t_i dS_i and (r_i - r_cg) x t_i dS_i of particle i (a solidSurface
// particle of a body of `centres`).
template <class Real> struct SurfaceTraction {
  SurfaceTractionInputs<Real> in;
  parallel::Span<const Vec3d> centres;  // r_cg per body
  sph::PeriodicBox<double> box;

  GCSPH_HD BodyLoadSums operator()(Index i) const
  {
    const Vec3d n = in.normal[i].template cast<double>();
    const double dS = static_cast<double>(in.area[i]);
    const sph::Mat3<Real>& g = in.gradU[i];
    // (G + G^T) n: (G n)_a = G_ab n_b (rows dotted with n), (G^T n)_b = G_ab n_a.
    const Vec3d gn{dot(g.r0.template cast<double>(), n), dot(g.r1.template cast<double>(), n),
                   dot(g.r2.template cast<double>(), n)};
    const Vec3d gtn = transposeTimes(g, in.normal[i]).template cast<double>();
    const double mu = static_cast<double>(in.rho[i]) * static_cast<double>(in.nu);
    const Vec3d fp = (-static_cast<double>(in.p[i]) * dS) * n;
    const Vec3d fv = (mu * dS) * (gn + gtn);
    const std::int32_t b = in.bodyId[i];
    const Vec3d centre = b >= 0 && b < centres.size() ? centres[b] : Vec3d{};  // invalid ids: only counted
    const Vec3d r = box.minimumImage(in.position[i].template cast<double>() - centre);
    return BodyLoadSums{fp, fv, cross(r, fp), cross(r, fv)};
  }
};

// The key of a particle for the per-body sums: its body for a solidSurface particle with a
// valid bodyId, bodies (one past the last) for a solidSurface particle with an invalid one
// (counted, reported), bodies + 1 (ignored) for every other particle.
struct SurfaceBodyKey {
  parallel::Span<const particles::ParticleKind> kind;
  parallel::Span<const std::int32_t> bodyId;
  std::uint32_t bodies;
  GCSPH_HD std::uint32_t operator()(Index i) const
  {
    if (kind[i] != particles::ParticleKind::solidSurface)
      return bodies + 1;
    const std::int32_t b = bodyId[i];
    return b >= 0 && static_cast<std::uint32_t>(b) < bodies ? static_cast<std::uint32_t>(b) : bodies;
  }
};

// The sums of (31)-(32) for the bodies of `centres` over the n particles of `in` (every span
// in exec's memory space, n entries; centres and out too, out with centres.size() + 1
// entries: the last one sums the solidSurface particles with an invalid bodyId). Returns how
// many such particles there were. sum must belong to exec's back-end.
template <class Real>
Index sumSurfaceTractions(const parallel::Exec& exec, Index n, const SurfaceTractionInputs<Real>& in,
                          parallel::Span<const Vec3d> centres, const sph::PeriodicBox<Real>& box,
                          parallel::SumByKey& sum, parallel::Span<BodyLoadSums> out);

extern template Index sumSurfaceTractions<float>(const parallel::Exec&, Index, const SurfaceTractionInputs<float>&,
                                                 parallel::Span<const Vec3d>, const sph::PeriodicBox<float>&,
                                                 parallel::SumByKey&, parallel::Span<BodyLoadSums>);
extern template Index sumSurfaceTractions<double>(const parallel::Exec&, Index, const SurfaceTractionInputs<double>&,
                                                  parallel::Span<const Vec3d>, const sph::PeriodicBox<double>&,
                                                  parallel::SumByKey&, parallel::Span<BodyLoadSums>);

}  // namespace gcsph::solids
