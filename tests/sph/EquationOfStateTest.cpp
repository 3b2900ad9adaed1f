// The equation of state (4), its inverse and d rho / d p (19).
#include "sph/EquationOfState.hpp"

#include <cmath>
#include <gtest/gtest.h>

using gcsph::sph::EquationOfState;

TEST(EquationOfState, ZeroPressureAtReferenceDensity)
{
  const EquationOfState<double> eos{1000, 10, 7};
  EXPECT_EQ(eos.pressure(1000), 0.0);
  EXPECT_EQ(eos.density(0), 1000.0);
}

TEST(EquationOfState, MatchesFormula)
{
  const EquationOfState<double> eos{1000, 10, 7};
  // p = rho0 cs^2 / gamma ((rho/rho0)^gamma - 1) at rho = 1010.
  EXPECT_NEAR(eos.pressure(1010), 1000.0 * 100 / 7 * (std::pow(1.01, 7) - 1), 1e-9);
  EXPECT_GT(eos.pressure(1010), 0);
  EXPECT_LT(eos.pressure(990), 0);
  // gamma = 1: linear, p = cs^2 (rho - rho0).
  const EquationOfState<double> linear{1000, 10, 1};
  EXPECT_NEAR(linear.pressure(1003), 300.0, 1e-9);
}

TEST(EquationOfState, InverseRoundTrips)
{
  const EquationOfState<double> eos{998.2, 15, 7};
  for (double rho = 900; rho <= 1100; rho += 12.5) {
    const double p = eos.pressure(rho);
    EXPECT_NEAR(eos.density(p), rho, 1e-10 * rho) << "rho " << rho;
  }
  for (double p = -1e4; p <= 1e5; p += 2.5e3)
    EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-9 * 1e5) << "p " << p;
  const EquationOfState<float> eosF{1000, 10, 7};
  EXPECT_NEAR(eosF.density(eosF.pressure(1020.f)), 1020.f, 1e-3f);
}

TEST(EquationOfState, BelowTensileLimitClampsToZeroDensity)
{
  const EquationOfState<double> eos{1000, 10, 7};
  const double limit = -1000.0 * 100 / 7;
  EXPECT_EQ(eos.density(limit * 1.5), 0.0);
  EXPECT_FALSE(std::isnan(eos.density(limit * 2)));
}

TEST(EquationOfState, DensityPerPressureIsTheDerivativeOfTheInverse)
{
  const EquationOfState<double> eos{1000, 10, 7};
  for (double rho : {950.0, 1000.0, 1040.0}) {
    const double p = eos.pressure(rho), h = 1e-2;
    const double fd = (eos.density(p + h) - eos.density(p - h)) / (2 * h);
    EXPECT_NEAR(eos.densityPerPressure(rho), fd, 1e-8 * std::abs(fd)) << "rho " << rho;
  }
  EXPECT_NEAR(eos.densityPerPressure(1000), 1.0 / 100, 1e-15);
}
