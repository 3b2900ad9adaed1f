// PeriodicBox: minimum image and wrap, per axis, on the host (the functions are GCSPH_HD
// and the same code runs in kernels; the brute-force tests exercise them on every back-end).
#include "sph/PeriodicBox.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gcsph::sph {
namespace {

template <class Real>
class PeriodicBoxTest : public ::testing::Test {};
using Reals = ::testing::Types<float, double>;
TYPED_TEST_SUITE(PeriodicBoxTest, Reals);

template <class Real>
PeriodicBox<Real> box(bool px, bool py, bool pz)
{
  PeriodicBox<Real> b;
  b.lower = Vec3<Real>{Real(-1), Real(0), Real(2)};
  b.length = Vec3<Real>{Real(2), Real(0.5), Real(4)};
  b.periodic[0] = px;
  b.periodic[1] = py;
  b.periodic[2] = pz;
  return b;
}

TYPED_TEST(PeriodicBoxTest, NonPeriodicAxesAreUntouched)
{
  using Real = TypeParam;
  const auto b = box<Real>(false, false, false);
  const Vec3<Real> d{Real(5), Real(-3), Real(0.7)};
  EXPECT_EQ(b.minimumImage(d), d);
  EXPECT_EQ(b.wrap(d), d);
  EXPECT_FALSE(b.anyPeriodic());
}

TYPED_TEST(PeriodicBoxTest, MinimumImageIsWithinHalfALength)
{
  using Real = TypeParam;
  const auto b = box<Real>(true, false, true);
  EXPECT_TRUE(b.anyPeriodic());
  for (double t = -9.9; t < 9.9; t += 0.37) {
    const Vec3<Real> d{Real(t), Real(t), Real(t)};
    const Vec3<Real> m = b.minimumImage(d);
    EXPECT_GE(m.x, Real(-1) - Real(1e-5));
    EXPECT_LT(m.x, Real(1) + Real(1e-5));
    EXPECT_GE(m.z, Real(-2) - Real(1e-5));
    EXPECT_LT(m.z, Real(2) + Real(1e-5));
    EXPECT_EQ(m.y, d.y) << "y is not periodic";
    // A whole number of lengths was removed.
    const double kx = (double(d.x) - double(m.x)) / 2.0;
    EXPECT_NEAR(kx, std::round(kx), 1e-4);
  }
  // Exact values: 1.5 of a length-2 axis is -0.5 away; the tie at L/2 goes to -L/2.
  EXPECT_EQ(b.minimumImage(Vec3<Real>{Real(1.5), 0, 0}).x, Real(-0.5));
  EXPECT_EQ(b.minimumImage(Vec3<Real>{Real(1), 0, 0}).x, Real(-1));
  EXPECT_EQ(b.minimumImage(Vec3<Real>{Real(-1), 0, 0}).x, Real(-1));
  EXPECT_EQ(b.minimumImage(Vec3<Real>{Real(0.25), 0, Real(-3.5)}).z, Real(0.5));
}

TYPED_TEST(PeriodicBoxTest, WrapBringsPositionsIntoTheBox)
{
  using Real = TypeParam;
  const auto b = box<Real>(true, true, false);
  EXPECT_EQ(b.wrap(Vec3<Real>{Real(1.5), Real(0.75), Real(9)}), (Vec3<Real>{Real(-0.5), Real(0.25), Real(9)}));
  EXPECT_EQ(b.wrap(Vec3<Real>{Real(1), Real(0.5), Real(2)}), (Vec3<Real>{Real(-1), Real(0), Real(2)}))
      << "the upper face maps to the lower one";
  EXPECT_EQ(b.wrap(Vec3<Real>{Real(-1), Real(0), Real(2)}), (Vec3<Real>{Real(-1), Real(0), Real(2)}));
  // Just below the lower face: floor rounds the tiny negative to a full period; the wrap
  // must still land inside [lower, lower + L).
  const Vec3<Real> w = b.wrap(Vec3<Real>{Real(-1) - Real(1e-30), -Real(1e-30), 0});
  EXPECT_GE(w.x, Real(-1));
  EXPECT_LT(w.x, Real(1));
  EXPECT_GE(w.y, Real(0));
  EXPECT_LT(w.y, Real(0.5));
  for (double t = -20; t < 20; t += 0.173) {
    const Vec3<Real> x = b.wrap(Vec3<Real>{Real(t), Real(t), Real(t)});
    EXPECT_GE(x.x, Real(-1));
    EXPECT_LT(x.x, Real(1));
    EXPECT_GE(x.y, Real(0));
    EXPECT_LT(x.y, Real(0.5));
    EXPECT_EQ(x.z, Real(t));
  }
}

}  // namespace
}  // namespace gcsph::sph
