// The quintic kernel (6) with NUMERICS.md's corrected signs and normalisations, and the
// Wendland C2 kernel: int W dV = 1 by Gauss-Legendre quadrature (exact for these piecewise
// polynomials) in 3-D, 2-D, 1-D; continuity of W, W', W'' at the knots q = 1, 2, 3;
// dW/dr against a central finite difference.
#include "sph/KernelConcept.hpp"
#include "sph/QuinticKernel.hpp"
#include "sph/WendlandKernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace gcsph::sph {
namespace {

static_assert(SphKernel<QuinticKernel<double>>);
static_assert(SphKernel<QuinticKernel<float>>);
static_assert(SphKernel<WendlandC2Kernel<double>>);

constexpr double pi = 3.14159265358979323846;

// 8-point Gauss-Legendre on [a, b]: exact for polynomials up to degree 15.
double gauss8(const std::function<double(double)>& f, double a, double b)
{
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double s = 0;
  for (int k = 0; k < 4; ++k) s += w[k] * (f(c - h * x[k]) + f(c + h * x[k]));
  return s * h;
}

// int_0^3h of f(r) over the pieces [0,h], [h,2h], [2h,3h] where the spline is polynomial.
double integratePieces(const std::function<double(double)>& f, double h, int pieces)
{
  double s = 0;
  for (int k = 0; k < pieces; ++k) s += gauss8(f, k * h, (k + 1) * h);
  return s;
}

TEST(QuinticKernel, NormalisedIn3D2D1D)
{
  for (double h : {1.0, 0.37, 2.5}) {
    const QuinticKernel<double> k(h);
    const double i3 = integratePieces([&](double r) { return 4 * pi * r * r * k.w(r); }, h, 3);
    const double i2 = integratePieces(
        [&](double r) { return 2 * pi * r * quinticSigma2D(h) * quinticShape(r / h); }, h, 3);
    const double i1 = integratePieces([&](double r) { return 2 * quinticSigma1D(h) * quinticShape(r / h); }, h, 3);
    EXPECT_NEAR(i3, 1.0, 1e-10) << "h = " << h;
    EXPECT_NEAR(i2, 1.0, 1e-10) << "h = " << h;
    EXPECT_NEAR(i1, 1.0, 1e-10) << "h = " << h;
  }
}

TEST(QuinticKernel, PaperSignsWouldNotBeNormalised)
{
  // The paper's +6 / +15 and 3/(359 pi h^3): shows that the test above can fail.
  const double h = 1;
  auto paperShape = [](double q) {
    double w = q < 3 ? std::pow(3 - q, 5) : 0;
    if (q < 2) w += 6 * std::pow(2 - q, 5);
    if (q < 1) w += 15 * std::pow(1 - q, 5);
    return w;
  };
  const double i3 = integratePieces([&](double r) { return 4 * pi * r * r * 3 / (359 * pi) * paperShape(r); }, h, 3);
  EXPECT_GT(std::fabs(i3 - 1), 0.1);
}

TEST(QuinticKernel, SmoothAtTheKnots)
{
  // W, W' continuous (values at q -/+ eps agree to O(eps)); W'' continuous (the one-sided
  // difference quotients of W' agree to O(eps)). W, W', W'' vanish at q = 3.
  // eps small against the scale of W (|W'| <= 75, |W''| <= 300 for the dimensionless shape).
  const double eps = 1e-8, epsFd = 1e-5;
  for (double q : {1.0, 2.0, 3.0}) {
    EXPECT_NEAR(quinticShape(q - eps), quinticShape(q + eps), 1e-5) << q;
    EXPECT_NEAR(quinticShapeDerivative(q - eps), quinticShapeDerivative(q + eps), 1e-4) << q;
    const double left = (quinticShapeDerivative(q - epsFd) - quinticShapeDerivative(q - 2 * epsFd)) / epsFd;
    const double right = (quinticShapeDerivative(q + 2 * epsFd) - quinticShapeDerivative(q + epsFd)) / epsFd;
    EXPECT_NEAR(left, right, 1e-1) << q;
  }
  EXPECT_EQ(quinticShape(3.0), 0.0);
  EXPECT_EQ(quinticShapeDerivative(3.0), 0.0);
  EXPECT_EQ(QuinticKernel<double>(1).w(3.5), 0.0);
  EXPECT_EQ(QuinticKernel<double>(1).supportRadius(), 3.0);
  // The kernel is flat at the origin (W'(0) = 0): the 5 (3^4 - 6 2^4 + 15) = 0 identity.
  EXPECT_NEAR(quinticShapeDerivative(0.0), 0.0, 1e-12);
}

TEST(QuinticKernel, DerivativeMatchesFiniteDifference)
{
  for (double h : {1.0, 0.2}) {
    const QuinticKernel<double> k(h);
    for (double q = 0.05; q < 3.0; q += 0.1) {
      const double r = q * h, dr = 1e-6 * h;
      const double fd = (k.w(r + dr) - k.w(r - dr)) / (2 * dr);
      EXPECT_NEAR(k.dwdr(r), fd, 1e-6 * std::fabs(k.dwdr(0.9 * h))) << "q = " << q << ", h = " << h;
      EXPECT_LE(k.dwdr(r), 0.0);
    }
  }
}

TEST(QuinticKernel, FloatAgreesWithDouble)
{
  const QuinticKernel<float> kf(0.5f);
  const QuinticKernel<double> kd(0.5);
  for (double r = 0.01; r < 1.5; r += 0.07) {
    EXPECT_NEAR(kf.w(static_cast<float>(r)), kd.w(r), 1e-5 * kd.w(0.0));
    EXPECT_NEAR(kf.dwdr(static_cast<float>(r)), kd.dwdr(r), 1e-5 * std::fabs(kd.dwdr(0.5)));
  }
}

TEST(WendlandC2Kernel, NormalisedAndDerivative)
{
  const double h = 0.7;
  const WendlandC2Kernel<double> k(h);
  const double i3 = integratePieces([&](double r) { return 4 * pi * r * r * k.w(r); }, 2 * h, 1);
  EXPECT_NEAR(i3, 1.0, 1e-10);
  EXPECT_EQ(k.supportRadius(), 2 * h);
  EXPECT_EQ(k.w(2 * h), 0.0);
  for (double q = 0.05; q < 2.0; q += 0.1) {
    const double r = q * h, dr = 1e-6 * h;
    EXPECT_NEAR(k.dwdr(r), (k.w(r + dr) - k.w(r - dr)) / (2 * dr), 1e-6 * std::fabs(k.dwdr(h)));
  }
}

}  // namespace
}  // namespace gcsph::sph
