#include "sph/common/ParticleSets.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace gcsph::test {

namespace {
bool inBlock(const int p[3], const int lo[3], const int hi[3])
{
  for (int k = 0; k < 3; ++k)
    if (p[k] < lo[k] || p[k] > hi[k]) return false;
  return true;
}
}  // namespace

ParticleSet makeLattice(const std::string& name, const LatticeSpec& spec)
{
  ParticleSet probes, rest;
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> u(-spec.disorder, spec.disorder);
  const bool wallLow[3] = {spec.walls.xLow, spec.walls.yLow, spec.walls.zLow};
  int p[3];
  for (p[2] = spec.lo[2]; p[2] <= spec.hi[2]; ++p[2]) {
    for (p[1] = spec.lo[1]; p[1] <= spec.hi[1]; ++p[1]) {
      for (p[0] = spec.lo[0]; p[0] <= spec.hi[0]; ++p[0]) {
        Vec3d x = spec.origin;
        for (int k = 0; k < 3; ++k) {
          // Draw for every component (so the pattern does not depend on the walls), keep
          // the wall layer on its wall.
          const double d = u(rng);
          const bool onWall = wallLow[k] && p[k] == spec.lo[k];
          x[k] += spec.delta0 * (p[k] + (onWall ? 0.0 : d));
        }
        ParticleSet& dst = inBlock(p, spec.probeLo, spec.probeHi) ? probes : rest;
        dst.positions.push_back(x);
      }
    }
  }
  ParticleSet set;
  set.name = name;
  set.delta0 = spec.delta0;
  set.probeCount = probes.size();
  set.positions = probes.positions;
  set.positions.insert(set.positions.end(), rest.positions.begin(), rest.positions.end());
  set.volumes.assign(set.positions.size(), spec.delta0 * spec.delta0 * spec.delta0);
  return set;
}

ParticleSet regularInterior(double delta0)
{
  LatticeSpec s;
  s.delta0 = delta0;
  return makeLattice("regularInterior", s);
}

ParticleSet disorderedInterior(double delta0, std::uint32_t seed)
{
  LatticeSpec s;
  s.delta0 = delta0;
  s.disorder = 0.2;
  s.seed = seed;
  return makeLattice("disorderedInterior", s);
}

ParticleSet flatWall(double disorder, double delta0)
{
  LatticeSpec s;
  s.delta0 = delta0;
  s.disorder = disorder;
  s.lo[2] = 0;
  s.probeLo[2] = s.probeHi[2] = 0;
  s.walls.zLow = true;
  return makeLattice("flatWall", s);
}

ParticleSet boxEdge(double disorder, double delta0)
{
  LatticeSpec s;
  s.delta0 = delta0;
  s.disorder = disorder;
  s.lo[0] = s.lo[2] = 0;
  s.probeLo[0] = s.probeHi[0] = 0;
  s.probeLo[2] = s.probeHi[2] = 0;
  s.walls.xLow = s.walls.zLow = true;
  return makeLattice("boxEdge", s);
}

ParticleSet boxCorner(double disorder, double delta0)
{
  LatticeSpec s;
  s.delta0 = delta0;
  s.disorder = disorder;
  s.lo[0] = s.lo[1] = s.lo[2] = 0;
  for (int k = 0; k < 3; ++k) s.probeLo[k] = s.probeHi[k] = 0;
  s.walls = {true, true, true};
  return makeLattice("boxCorner", s);
}

ParticleSet sphereSurface(double radius, double disorder, double delta0)
{
  if (radius < 2) throw std::invalid_argument("sphereSurface: radius below 2 delta0");
  const double rs = radius * delta0;
  // Surface layer: Fibonacci points, about one per delta0^2 of area.
  const double pi = 3.14159265358979323846;
  const int n = static_cast<int>(std::lround(4 * pi * radius * radius));
  const double golden = pi * (3 - std::sqrt(5.0));
  ParticleSet probes, rest;
  for (int k = 0; k < n; ++k) {
    const double z = 1 - (2 * k + 1.0) / n;
    const double rho = std::sqrt(1 - z * z);
    const Vec3d x{rs * rho * std::cos(golden * k), rs * rho * std::sin(golden * k), rs * z};
    (z > 0 ? probes : rest).positions.push_back(x);
  }
  // Fluid: a disordered lattice outside the sphere, half a spacing off the surface, and
  // 4 layers beyond the support of every surface particle (R = 3 delta0).
  const int m = static_cast<int>(std::ceil(radius + 4));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-disorder, disorder);
  for (int k = -m; k <= m; ++k)
    for (int j = -m; j <= m; ++j)
      for (int i = -m; i <= m; ++i) {
        const Vec3d x{delta0 * (i + u(rng)), delta0 * (j + u(rng)), delta0 * (k + u(rng))};
        if (norm(x) > rs + 0.5 * delta0) rest.positions.push_back(x);
      }
  ParticleSet set;
  set.name = "sphereSurface";
  set.delta0 = delta0;
  set.probeCount = probes.size();
  set.positions = probes.positions;
  set.positions.insert(set.positions.end(), rest.positions.begin(), rest.positions.end());
  set.volumes.assign(set.positions.size(), delta0 * delta0 * delta0);
  return set;
}

ParticleSet isolatedPair(double delta0)
{
  ParticleSet set;
  set.name = "isolatedPair";
  set.delta0 = delta0;
  set.positions = {Vec3d{0, 0, 0}, Vec3d{0.7 * delta0, 0.2 * delta0, -0.1 * delta0}};
  set.volumes.assign(2, delta0 * delta0 * delta0);
  set.probeCount = 2;
  return set;
}

ParticleSet coplanarLayer(double delta0)
{
  LatticeSpec s;
  s.delta0 = delta0;
  s.lo[2] = s.hi[2] = 0;
  s.probeLo[2] = s.probeHi[2] = 0;
  ParticleSet set = makeLattice("coplanarLayer", s);
  return set;
}

ParticleSet collinearRow(double delta0)
{
  LatticeSpec s;
  s.delta0 = delta0;
  s.lo[1] = s.hi[1] = 0;
  s.lo[2] = s.hi[2] = 0;
  s.probeLo[1] = s.probeHi[1] = 0;
  s.probeLo[2] = s.probeHi[2] = 0;
  return makeLattice("collinearRow", s);
}

}  // namespace gcsph::test
