#pragma once
// PolynomialField: a random linear or quadratic scalar field
//   f(x) = c + g.y + y^T H y / 2,  y = x - x0,
// (H symmetric; zero for a linear field) with its exact gradient and Laplacian, for the
// exactness tests. Coefficients uniform in [-1, 1]. The expansion point x0 is put near
// the tested particles: the round-off of f_i - f_j in float is eps |f| while the
// Laplacian sees |H| h^2, so a field whose values are large against its variation over
// one support (x0 far away) measures float's resolution of f, not the operator.
#include "parallel/Vec3.hpp"

#include <cmath>
#include <cstdint>
#include <random>

namespace gcsph::test {

struct PolynomialField {
  double c = 0;
  Vec3d g{};
  double h[3][3] = {};
  Vec3d x0{};

  static PolynomialField random(std::uint32_t seed, bool quadratic)
  {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    PolynomialField p;
    p.c = u(rng);
    p.g = Vec3d{u(rng), u(rng), u(rng)};
    if (quadratic)
      for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) p.h[a][b] = p.h[b][a] = u(rng);
    return p;
  }

  double value(const Vec3d& xAbs) const
  {
    const Vec3d x = xAbs - x0;
    double q = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) q += x[a] * h[a][b] * x[b];
    return c + dot(g, x) + 0.5 * q;
  }
  Vec3d gradient(const Vec3d& xAbs) const
  {
    const Vec3d x = xAbs - x0;
    Vec3d d = g;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) d[a] += h[a][b] * x[b];
    return d;
  }
  double laplacian() const { return h[0][0] + h[1][1] + h[2][2]; }
  double hessianNorm() const
  {
    double s = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s += h[a][b] * h[a][b];
    return std::sqrt(s);
  }
};

}  // namespace gcsph::test
