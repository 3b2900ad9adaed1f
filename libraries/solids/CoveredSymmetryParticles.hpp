#pragma once
// Symmetry-layer particles a body covers (NUMERICS.md and the paper are silent). A body
// whose end lies on a symmetry plane (tutorials/settlingCylinder's prism, tutorials/dkt's)
// continues through the plane in the mirror image, so the layer particles inside its
// section stand where the mirror image has solid. They are marked once per step, after the
// sort, the surface kinematics at x^n and the neighbour list (sph::FluidSolver's covered
// mask), and a marked particle stands for the solid there: it takes the values of its
// nearest surface particle, which (27) does not overwrite, and it is neither a fallback nor
// checked for cavitation (its pressure is that surface particle's, which is checked). It
// stays in the fluid's sums with V = m / rho like any boundary particle: beyond the plane
// it is the mirror of the solid next to the fluid, without which the fluid at the edge
// where the body's side meets the plane has no boundary behind it.
//
// The test, per symmetry particle i: its NEAREST solidSurface neighbour j within the
// support (the step's list), and i is covered where it lies behind j's tangent plane,
//   (x_i - x_j) . n_j < 0        (n_j out of the body).
// Inside a convex section every face plane has the point behind it, so the nearest
// sample's plane says "inside" there; outside, the nearest sample of a convex corner lies
// on a face the point is in front of (the samples are patch centres, delta0/2 from the
// corner: the other face's sample is nearer). A symmetry particle with no surface particle
// within the support is not covered: deep inside a large section it has no fluid
// neighbour and no fluid particle sees it; it keeps its values with (27)'s no-fluid
// fallback, as before.
//
// The values: p_i = p_j, rho_i = rho_j (the wall pressure (25) of the last stage and its
// density by (4)) and the body's surface velocity (33) u_j less its component along the
// plane's normal n_i (the plane's u . n = 0): the solid's values at the nearest point of
// its surface, as a dummy particle of a wall carries the wall's. They are also what the
// particle starts from when the body moves off it (its values then come from (27) in the
// next evaluation; the step's grad^c u and lap^c u, computed before the boundary values,
// read its velocity once).
//
// Why (measured 2026-12-17): with (27) at those particles (and the Shepard means of
// SymmetryBoundary.hpp where it was ill-conditioned), tutorials/dkt on the GPU (float,
// delta0 2.5e-4) stopped at 40.8 ms with p = -147 Pa (below the tensile limit -143 Pa of
// (4)) at a symmetry particle 0.07-0.1 mm inside the trailing prism's section, every fluid
// particle above -140 Pa: (27) extrapolated from a few fluid particles at the edge of its
// support. Left out of the sums instead (V = 0), the fluid at the edge of the prism's end
// lost its boundary: a fluid particle there, shifted to 0.25 delta0 from the plane, reached
// rho / rho0 = 1.35 at 20 ms on the GPU (dkt), and at 21 ms on the CPU in an 8 x 10 x 1 mm
// slab with the two prisms (float); with the surface's values in the sums the same slab ran
// its 40 ms with rho / rho0 within [0.9986, 1.0011] (75 ms when continued: [0.9989, 1.0023]).
#include "parallel/Exec.hpp"
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"
#include "sph/CsrNeighbourView.hpp"

#include <cstdint>

namespace gcsph::solids {

template <class Real> struct CoveredSymmetryInputs {
  parallel::Span<const particles::ParticleKind> kind{};
  parallel::Span<const Vec3<Real>> normal{}; // symmetry: the plane's (into the fluid); solid surface: out of the body
};

template <class Real> struct CoveredSymmetryOutputs {
  parallel::Span<std::int32_t> covered{}; // 1 for a covered symmetry particle, else 0 (every particle)
  parallel::Span<Real> p{}, rho{};        // written at covered particles only
  parallel::Span<Vec3<Real>> velocity{};  // written at covered particles only
};

template <class Real, class NV> struct MarkCoveredSymmetry {
  NV nv;
  CoveredSymmetryInputs<Real> in;
  CoveredSymmetryOutputs<Real> out;

  GCSPH_HD void operator()(Index i) const
  {
    if (in.kind[i] != particles::ParticleKind::symmetry) {
      out.covered[i] = 0;
      return;
    }
    Index best = -1;
    Real bestR2 = Real(0);
    Vec3<Real> bestRij{};
    nv.forEachNeighbour(i, [&](Index j, const Vec3<Real>& rij, Real r2) {
      if (in.kind[j] != particles::ParticleKind::solidSurface)
        return;
      if (best < 0 || r2 < bestR2) {
        best = j;
        bestR2 = r2;
        bestRij = rij;
      }
    });
    const bool covered = best >= 0 && dot(bestRij, in.normal[best]) < Real(0); // rij = x_i - x_j
    out.covered[i] = covered ? 1 : 0;
    if (!covered)
      return;
    const Vec3<Real> n = in.normal[i];
    const Vec3<Real> u = out.velocity[best];
    out.velocity[i] = u - dot(u, n) * n;
    out.p[i] = out.p[best];
    out.rho[i] = out.rho[best];
  }
};

// Marks the covered symmetry particles of the store (every entry of out.covered is
// written) and gives them their nearest surface particle's values (see the header).
// out.p, out.rho, out.velocity are the store's own fields: the kernel reads them at solid
// surface particles and writes them at covered symmetry particles only. Returns nothing:
// no host round trip in the step (sph::FluidSolver counts the mask at its diagnostics).
template <class Real>
void markCoveredSymmetryParticles(const parallel::Exec& exec, const sph::CsrNeighbourView<Real>& nv,
                                  const CoveredSymmetryInputs<Real>& in, const CoveredSymmetryOutputs<Real>& out);

extern template void markCoveredSymmetryParticles<float>(const parallel::Exec&, const sph::CsrNeighbourView<float>&,
                                                         const CoveredSymmetryInputs<float>&,
                                                         const CoveredSymmetryOutputs<float>&);
extern template void markCoveredSymmetryParticles<double>(const parallel::Exec&, const sph::CsrNeighbourView<double>&,
                                                          const CoveredSymmetryInputs<double>&,
                                                          const CoveredSymmetryOutputs<double>&);

} // namespace gcsph::solids
