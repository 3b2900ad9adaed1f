#pragma once
// The configurations (a)-(f) of the exactness tests and the fields sampled on them.
#include "sph/common/OperatorRun.hpp"
#include "sph/common/ParticleSets.hpp"
#include "sph/common/PolynomialField.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace gcsph::test {

// (a) regular interior, (b) disordered interior (20 % of delta0), (c) flat wall,
// (d) box edge, (e) box corner, (f) surface layer of a sphere; (c)-(f) with the fluid
// disordered by 20 % too (the wall layers stay on their walls).
inline std::vector<ParticleSet> exactnessSets()
{
  return {regularInterior(), disorderedInterior(), flatWall(0.2), boxEdge(0.2), boxCorner(0.2),
          sphereSurface(4, 0.2)};
}

// One scalar field and a vector field (three independent components) of the same degree.
struct PolynomialFields {
  PolynomialField f;
  PolynomialField u[3];

  // Expanded about x0 (PolynomialField.hpp says why).
  static PolynomialFields random(std::uint32_t seed, bool quadratic, const Vec3d& x0)
  {
    PolynomialFields p;
    p.f = PolynomialField::random(seed, quadratic);
    p.f.x0 = x0;
    for (int k = 0; k < 3; ++k) {
      p.u[k] = PolynomialField::random(seed * 31 + 7 * (k + 1), quadratic);
      p.u[k].x0 = x0;
    }
    return p;
  }
  FieldInput sample(const ParticleSet& set) const
  {
    FieldInput in;
    for (const Vec3d& x : set.positions) {
      in.f.push_back(f.value(x));
      in.u.push_back(Vec3d{u[0].value(x), u[1].value(x), u[2].value(x)});
    }
    return in;
  }
};

// The mean position of the probes of a set.
inline Vec3d probeCentroid(const ParticleSet& set)
{
  Vec3d c{};
  for (Index i = 0; i < set.probeCount; ++i) c += set.positions[i];
  return c * (1.0 / set.probeCount);
}

inline double relativeError(const Vec3d& num, const Vec3d& exact)
{
  const double scale = norm(exact) > 1 ? norm(exact) : 1.0;
  return norm(num - exact) / scale;
}
inline double relativeError(double num, double exact, double scale)
{
  const double s = std::fabs(exact) > scale ? std::fabs(exact) : scale;
  return std::fabs(num - exact) / (s > 0 ? s : 1.0);
}

template <class Real>
constexpr double exactTolerance()
{
  return sizeof(Real) == sizeof(double) ? 1e-10 : 1e-4;
}

}  // namespace gcsph::test
