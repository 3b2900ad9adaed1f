#pragma once
// Particle-set generators for the operator tests: regular and disordered lattices, a
// half-space with a wall layer, an edge and a corner of a box, a sphere's surface layer
// with fluid outside, and degenerate neighbourhoods. Positions in double (converted to the
// tested precision by the harness); volumes V = delta0^3 for every particle
// (NUMERICS.md, Notation). The particles to test ("probes") come first: indices
// [0, probeCount), so a pass runs over ParticleRange{0, probeCount}.
#include "parallel/Index.hpp"
#include "parallel/Vec3.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace gcsph::test {

struct ParticleSet {
  std::string name;
  std::vector<Vec3d> positions;
  std::vector<double> volumes;
  Index probeCount = 0;
  double delta0 = 1;

  Index size() const { return static_cast<Index>(positions.size()); }
};

// Which faces of a lattice block are walls: the lattice layer on such a face is the wall
// layer (not displaced along the face normal, so it stays exactly on the wall).
struct LatticeWalls {
  bool xLow = false, yLow = false, zLow = false;
};

struct LatticeSpec {
  int lo[3] = {-5, -5, -5};  // integer lattice coordinates, inclusive
  int hi[3] = {5, 5, 5};
  int probeLo[3] = {-1, -1, -1};  // probes: lattice points in this inclusive block
  int probeHi[3] = {1, 1, 1};
  double delta0 = 1;
  double disorder = 0;  // each component displaced uniformly in [-disorder, disorder] * delta0
  std::uint32_t seed = 1;
  LatticeWalls walls{};
  Vec3d origin{};  // position of lattice point (0, 0, 0) before displacement
};

ParticleSet makeLattice(const std::string& name, const LatticeSpec& spec);

// The six configurations of the exactness tests (a)-(f), at spacing delta0 (h = delta0,
// R = 3 delta0 for the quintic kernel), with 20 % disorder where stated.
ParticleSet regularInterior(double delta0 = 1);
ParticleSet disorderedInterior(double delta0 = 1, std::uint32_t seed = 7);
ParticleSet flatWall(double disorder, double delta0 = 1);  // probes on the wall layer z = 0
ParticleSet boxEdge(double disorder, double delta0 = 1);   // probes on the edge x = z = 0
ParticleSet boxCorner(double disorder, double delta0 = 1); // probe at the corner (0, 0, 0)
// Fluid (disordered lattice) outside a sphere of radius radius * delta0 centred at the
// origin, plus one layer of surface particles on the sphere (Fibonacci points); probes:
// the surface particles of the upper hemisphere.
ParticleSet sphereSurface(double radius, double disorder, double delta0 = 1);

// Degenerate neighbourhoods: a pair of particles (each has one neighbour); a plane of
// particles (coplanar neighbours); a line of particles (collinear neighbours).
ParticleSet isolatedPair(double delta0 = 1);
ParticleSet coplanarLayer(double delta0 = 1);
ParticleSet collinearRow(double delta0 = 1);

}  // namespace gcsph::test
