#pragma once
// The explicit stability of the mass correction (14) (NUMERICS.md, "Mass correction").
// Linearised about rest on a regular lattice of spacing delta0 (V = delta0^3, B = Bhat = b I,
// p = cs^2 (rho - rho0) from (4)), (14) is a diffusion of the density:
//   d rho/dt = Gamma dt cs^2 [ s1(k) - s2(k) ] rho   for a Fourier mode exp(i k.x), with
//   s1(k) = b sum_j 2 V (dW/dr / r) (1 - cos k.r_j)      rho L1 / p: the narrow Laplacian of p,
//   s2(k) = - b^2 | sum_j V sin(k.r_j) dW/dr e_j |^2       rho L2 / p: div of the corrected grad p,
// sums over the lattice points r_j != 0 within the support. Both tend to -|k|^2 for a long
// wave (their difference, which (14) drives to zero, to 0); s1 - s2 is most negative at the
// checkerboard k = (pi, pi, pi) / delta0, where sin(k.r_j) = 0 and L2 is blind:
//   s1 - s2 = -kappa,  kappa = 4 b V sum_{j : l + m + n odd} |dW/dr(r_j)| / r_j,  r_j = (l, m, n) delta0.
// The predictor-corrector (20)-(22) is a two-stage second-order Runge-Kutta scheme, stable for
// a real negative z = lambda dt down to z = -2, so (14) alone is stable on the lattice for
//   N = Gamma (cs dt / delta0)^2  <=  2 / (kappa delta0^2)    (0.50 at R = 3 delta0, 0.33 at 2.4).
// Measured (tests/stability/RESULTS.md, 2026-12-17, the cavity at delta0 = 0.1 and 0.05, CPU):
// the fluid particle in the corner under the lid's downstream end goes first, at N between
// 0.298 and 0.31 for R = 3 (0.60-0.62 of the lattice's bound) and between 0.23 and 0.26 for
// R = 2.4 (0.72-0.81 of it), whatever cs, the courant factor and delta0 (the one-sided support there
// strengthens L1 through Bhat). gcsphSolve logs N and warns above massCorrectionWarnFraction
// of the lattice's bound.
#include "sph/KernelConcept.hpp"
#include "sph/QuinticKernel.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace gcsph::sph {

// The fraction of the lattice's bound above which gcsphSolve warns (measured: 0.60-0.62 at
// R = 3 delta0, the lower of the two supports' fractions).
inline constexpr double massCorrectionWarnFraction = 0.6;

// s1(k) and s2(k) above, times delta0^2 (dimensionless); k in 1/m.
struct MassCorrectionSymbol {
  double narrow = 0; // s1 delta0^2
  double wide = 0;   // s2 delta0^2
  double rate() const { return narrow - wide; } // (s1 - s2) delta0^2 <= 0
};

template <SphKernel K>
MassCorrectionSymbol massCorrectionSymbol(const K& kernel, double delta0, const std::array<double, 3>& k)
{
  const double support = static_cast<double>(kernel.supportRadius());
  const int n = static_cast<int>(std::ceil(support / delta0));
  const double volume = delta0 * delta0 * delta0;
  double narrow = 0, moment = 0;
  std::array<double, 3> g{0, 0, 0};
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b)
      for (int c = -n; c <= n; ++c) {
        const std::array<double, 3> x{a * delta0, b * delta0, c * delta0};
        const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        if (r == 0 || !(r < support))
          continue;
        const double dwdr = static_cast<double>(kernel.dwdr(static_cast<typename K::RealType>(r)));
        const double phase = k[0] * x[0] + k[1] * x[1] + k[2] * x[2];
        narrow += 2 * volume * dwdr / r * (1 - std::cos(phase));
        moment -= volume * x[0] * x[0] * dwdr / r;
        for (int d = 0; d < 3; ++d)
          g[static_cast<std::size_t>(d)] += volume * std::sin(phase) * dwdr * x[static_cast<std::size_t>(d)] / r;
      }
  // B (10) and Bhat (11) on the lattice: b I with 1 / b = -sum_j V x_j^2 dW/dr / r (the
  // raw gradient's 1.5 % shortfall at R = 2.4 delta0 corrected; Bhat = B there, as
  // L1 must be exact for x^2): narrow carries b once, wide b^2 (grad p, then its div).
  const double b = 1 / moment;
  const double d2 = delta0 * delta0;
  return {b * narrow * d2, -b * b * (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) * d2};
}

// kappa delta0^2: the checkerboard's rate, the largest of -(s1 - s2) delta0^2.
template <SphKernel K> double massCorrectionCheckerboardRate(const K& kernel, double delta0)
{
  const double pi = std::numbers::pi / delta0;
  return -massCorrectionSymbol(kernel, delta0, {pi, pi, pi}).rate();
}

struct MassCorrectionStability {
  double number = 0;       // N = Gamma (cs dt / delta0)^2
  double latticeLimit = 0; // 2 / (kappa delta0^2): N's bound on the lattice
  double warnLimit = 0;    // massCorrectionWarnFraction of it
  bool warn() const { return number > warnLimit; }
};

// For the solver's kernel: the quintic (6) with R = support delta0.
inline MassCorrectionStability massCorrectionStability(double Gamma, double dt, double cs, double delta0,
                                                       double support)
{
  const QuinticKernel<double> kernel(support * delta0 / QuinticKernel<double>::kappa);
  const double limit = 2 / massCorrectionCheckerboardRate(kernel, delta0);
  const double courant = cs * dt / delta0;
  return {Gamma * courant * courant, limit, massCorrectionWarnFraction * limit};
}

} // namespace gcsph::sph
