// The mass correction's explicit stability bound (sph/MassCorrectionStability.hpp): the
// lattice symbols of (14)'s two Laplacians, the checkerboard as their worst mode, and N.
#include "sph/MassCorrectionStability.hpp"
#include "sph/QuinticKernel.hpp"
#include "sph/WendlandKernel.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

namespace {

using gcsph::sph::massCorrectionCheckerboardRate;
using gcsph::sph::massCorrectionStability;
using gcsph::sph::massCorrectionSymbol;
using gcsph::sph::QuinticKernel;
using gcsph::sph::WendlandC2Kernel;

QuinticKernel<double> quintic(double supportInDelta0, double delta0)
{
  return QuinticKernel<double>(supportInDelta0 * delta0 / QuinticKernel<double>::kappa);
}

// A long wave: both symbols are the Laplacian's -|k|^2 (times delta0^2), so (14) leaves it
// alone; a wrong factor (the 2 of L1, V, b, the sign) fails here.
TEST(MassCorrectionStability, ALongWaveSeesBothLaplaciansAsMinusKSquared)
{
  const double delta0 = 0.01;
  for (const double support : {2.4, 3.0}) {
    const auto kernel = quintic(support, delta0);
    for (const std::array<double, 3> dir : {std::array<double, 3>{1, 0, 0}, {0.6, 0.8, 0}, {0.48, 0.6, 0.64}}) {
      const double kd = 0.02; // |k| delta0 (the symbols differ from -k^2 by O(k^2 R^2))
      const std::array<double, 3> k{dir[0] * kd / delta0, dir[1] * kd / delta0, dir[2] * kd / delta0};
      const auto s = massCorrectionSymbol(kernel, delta0, k);
      EXPECT_NEAR(s.narrow / -(kd * kd), 1.0, 1e-3) << "support " << support;
      EXPECT_NEAR(s.wide / -(kd * kd), 1.0, 1e-3) << "support " << support;
      EXPECT_LT(std::abs(s.rate()), 1e-3 * kd * kd) << "support " << support;
    }
  }
}

// No mode of the lattice's Brillouin zone decays faster than the checkerboard: its rate is
// the bound. A scan over a 9^3 grid of k in [0, pi/delta0]^3.
TEST(MassCorrectionStability, TheCheckerboardIsTheFastestMode)
{
  const double delta0 = 0.02;
  for (const double support : {2.4, 3.0}) {
    const auto kernel = quintic(support, delta0);
    const double checker = massCorrectionCheckerboardRate(kernel, delta0);
    double worst = 0;
    for (int a = 0; a <= 8; ++a)
      for (int b = 0; b <= 8; ++b)
        for (int c = 0; c <= 8; ++c) {
          const double step = std::numbers::pi / (8 * delta0);
          worst = std::max(worst, -massCorrectionSymbol(kernel, delta0, {a * step, b * step, c * step}).rate());
        }
    EXPECT_NEAR(worst, checker, 1e-12 * checker) << "support " << support;
    // The checkerboard is invisible to the wide Laplacian (sin(k.r_j) = 0 on the lattice).
    const double pi = std::numbers::pi / delta0;
    EXPECT_LT(std::abs(massCorrectionSymbol(kernel, delta0, {pi, pi, pi}).wide), 1e-20);
  }
}

// The bound 2 / (kappa delta0^2) is a number of the kernel's shape alone (delta0 drops
// out), and as an independent Python scan of the lattice sums over k gave: 0.5002 at R = 3
// delta0, 0.3227 at 2.4 (tests/stability/RESULTS.md); the measured corner limits (0.30,
// 0.25) lie below it.
TEST(MassCorrectionStability, TheLatticeBoundOfTheQuinticKernel)
{
  const auto atSpacing = [](double support, double delta0) {
    return massCorrectionStability(1, 1e-4, 10, delta0, support).latticeLimit;
  };
  EXPECT_NEAR(atSpacing(3, 0.05), 0.50015, 2e-4);
  EXPECT_NEAR(atSpacing(2.4, 0.05), 0.32272, 2e-4);
  EXPECT_NEAR(atSpacing(3, 1e-4) / atSpacing(3, 0.05), 1.0, 1e-10);
  EXPECT_NEAR(atSpacing(2.4, 2.5e-4) / atSpacing(2.4, 0.1), 1.0, 1e-10);
}

TEST(MassCorrectionStability, TheNumberAndTheWarning)
{
  // The cavity at delta0 = 0.05, cs = 10, dt = 5e-4 (cs dt / delta0 = 0.1): N = Gamma / 100.
  const auto gentle = massCorrectionStability(10, 5e-4, 10, 0.05, 3);
  EXPECT_NEAR(gentle.number, 0.1, 1e-12);
  EXPECT_FALSE(gentle.warn());
  EXPECT_NEAR(gentle.warnLimit, gcsph::sph::massCorrectionWarnFraction * gentle.latticeLimit, 1e-15);
  // Measured unstable within 40 steps (courant factor 0.5, Gamma 2: N = 0.41).
  EXPECT_TRUE(massCorrectionStability(2, 0.5 * 0.05 / 11, 10, 0.05, 3).warn());
  // Measured stable (courant factor 0.3, Gamma 4: N = 0.2975) and not warned (0.6 of 0.5002 =
  // 0.3001); at support 2.4 the same N is warned (0.6 of 0.3227 = 0.194).
  EXPECT_FALSE(massCorrectionStability(4, 0.3 * 0.05 / 11, 10, 0.05, 3).warn());
  EXPECT_TRUE(massCorrectionStability(4, 0.3 * 0.05 / 11, 10, 0.05, 2.4).warn());
  // Gamma 0: no diffusion, nothing to warn about.
  EXPECT_FALSE(massCorrectionStability(0, 1e-3, 10, 0.05, 3).warn());
}

// Another kernel through the same sums (the kernel is a template parameter).
TEST(MassCorrectionStability, AnyKernel)
{
  const double delta0 = 0.01;
  const WendlandC2Kernel<double> kernel(1.5 * delta0); // R = 3 delta0
  const double rate = massCorrectionCheckerboardRate(kernel, delta0);
  EXPECT_GT(rate, 0);
  EXPECT_TRUE(std::isfinite(rate));
  const auto s = massCorrectionSymbol(kernel, delta0, {0.05 / delta0, 0, 0});
  EXPECT_NEAR(s.narrow / -(0.05 * 0.05), 1.0, 1e-3);
}

} // namespace
