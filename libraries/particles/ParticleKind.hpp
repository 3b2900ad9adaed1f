#pragma once
// What a particle is (DESIGN.md, particles; NUMERICS.md, Boundary conditions (2.5)).
// Stored as one byte per particle; written to `kind` files as OpenFOAM labels 0..3.
#include <cstdint>

namespace gcsph::particles {

enum class ParticleKind : std::uint8_t {
  fluid = 0,         // integrated: u and rho by (20)-(24), positions moved and shifted
  wall = 1,          // one layer on a domain wall: Dirichlet u, Neumann p (25)
  symmetry = 2,      // one layer on a symmetry plane: u.n = 0, Neumann u_t and p (27)
  solidSurface = 3,  // one layer on a rigid body's surface: u from (33), Neumann p (25)
};

// The largest valid value, for checks of data read from files.
inline constexpr std::uint8_t lastParticleKind = static_cast<std::uint8_t>(ParticleKind::solidSurface);

}  // namespace gcsph::particles
