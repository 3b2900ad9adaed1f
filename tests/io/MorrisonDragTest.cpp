// io/MorrisonDrag.hpp: (38) against values worked out by hand, term by term, and its limits.
#include "io/MorrisonDrag.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace gcsph::test {
namespace {

TEST(MorrisonDrag, MatchesHandValues)
{
  // Re = 5: 24/5 = 4.8; 2.6 (1) / (1 + 1^1.52) = 1.3; with b = 5/2.63e5 = 1.90114e-5,
  // 0.411 b^-7.94 / (1 + b^-8) = 0.411 b^0.06 / (b^8 + 1) = 0.411 exp(0.06 ln b)
  // = 0.411 exp(0.06 (-10.87046)) = 0.411 (0.520884) = 0.214083; 0.25 (5e-6)/(1 + 5e-6) = 1.25e-6.
  EXPECT_NEAR(io::morrisonSphereDrag(5.0), 4.8 + 1.3 + 0.214083 + 1.25e-6, 2e-6);
  // Re = 2.63e5: 24/2.63e5 = 9.12548e-5; a = 52600, a^1.52 = exp(1.52 ln 52600) = exp(1.52 (10.87047))
  // = exp(16.52311) = 1.49934e7, 2.6 a / (1 + a^1.52) = 136760 / 1.49934e7 = 0.0091214;
  // b = 1: 0.411 / 2 = 0.2055; c = 0.263: 0.25 (0.263) / 1.263 = 0.0520586.
  EXPECT_NEAR(io::morrisonSphereDrag(2.63e5), 9.12548e-5 + 0.0091214 + 0.2055 + 0.0520586, 2e-6);
}

TEST(MorrisonDrag, StokesLimitAndSmallRe)
{
  // Creeping flow: 24/Re dominates; at Re = 1e-3 the second term is 2.6 (2e-4) = 5.2e-4
  // and the third 0.411 (3.80228e-9)^0.06 = 0.411 exp(0.06 (-19.38766)) = 0.411 (0.312466) = 0.128424.
  EXPECT_NEAR(io::morrisonSphereDrag(1e-3), 24000.0 + 5.2e-4 + 0.128424, 2e-6);
  // No overflow far below: the third term's form b^0.06/(b^8+1) keeps it finite.
  EXPECT_TRUE(std::isfinite(io::morrisonSphereDrag(1e-40)));
  EXPECT_NEAR(io::morrisonSphereDrag(1e-40) * 1e-40, 24.0, 1e-12);
  EXPECT_THROW(io::morrisonSphereDrag(0), core::Error);
  EXPECT_THROW(io::morrisonSphereDrag(-1), core::Error);
  EXPECT_THROW(io::morrisonSphereDrag(std::nan("")), core::Error);
}

} // namespace
} // namespace gcsph::test
