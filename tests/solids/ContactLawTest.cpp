// The contact law (libraries/solids ContactLaw.hpp): k and c from e, t_c and m* give the
// damped oscillator that lasts t_c and rebounds with e; the sub-step mean of the normal
// force against quadrature; the tangential spring's stick, slip (exactly mu F_n) and
// rotation into the tangent plane; the effective mass; the errors.
#include "solids/ContactLaw.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>

namespace gcsph::solids {
namespace {

constexpr double pi = std::numbers::pi;

TEST(ContactLaw, SpringAndDashpotGiveTheContactTimeAndRestitution)
{
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9, 1.0})
    for (double m : {1e-6, 2.5})
      for (double tc : {1e-5, 3e-3}) {
        const NormalLaw law = linearSpringDashpot(e, tc, m);
        // m x'' + c x' + k x = 0: half a damped period is t_c, the decay over it is e.
        const double zetaW0 = law.damping / (2.0 * m);
        const double wd = std::sqrt(law.stiffness / m - zetaW0 * zetaW0);
        EXPECT_NEAR(pi / wd, tc, 1e-12 * tc) << "e " << e;
        EXPECT_NEAR(std::exp(-zetaW0 * tc), e, 1e-12) << "e " << e;
      }
  EXPECT_EQ(linearSpringDashpot(1.0, 1e-3, 1.0).damping, 0.0);
  EXPECT_THROW(linearSpringDashpot(0.0, 1e-3, 1.0), core::Error);
  EXPECT_THROW(linearSpringDashpot(1.1, 1e-3, 1.0), core::Error);
  EXPECT_THROW(linearSpringDashpot(0.5, 0.0, 1.0), core::Error);
  EXPECT_THROW(linearSpringDashpot(0.5, 1e-3, std::numeric_limits<double>::infinity()), core::Error);
}

TEST(ContactLaw, EffectiveMass)
{
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(effectiveMass(2.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(effectiveMass(1.0, 3.0), 0.75);
  EXPECT_EQ(effectiveMass(inf, 3.0), 3.0);
  EXPECT_EQ(effectiveMass(3.0, inf), 3.0);
  EXPECT_TRUE(std::isinf(effectiveMass(inf, inf)));
}

// The mean of k delta(s) + c delta' (Hertz: k_h delta^1.5 + c_h delta^0.25 delta') over the
// s in [-h/2, h/2] with delta(s) > 0, by the midpoint rule on a fine grid.
double quadrature(const NormalLaw& law, double depth, double rate, double h)
{
  const int n = 200000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double s = -0.5 * h + (k + 0.5) * h / n;
    const double d = depth + rate * s;
    if (d > 0.0)
      sum += law.model == NormalModel::linear ? law.stiffness * d + law.damping * rate
                                              : law.stiffness * d * std::sqrt(d) + law.damping * std::pow(d, 0.25) * rate;
  }
  return sum / n;
}

TEST(ContactLaw, SubStepMeanOfTheNormalForce)
{
  const NormalLaw law{NormalModel::linear, 1e4, 20.0};
  const double h = 1e-4;
  // Inside a contact: the law itself.
  EXPECT_DOUBLE_EQ(meanNormalForce(law, 1e-3, 0.5, h), 1e4 * 1e-3 + 20.0 * 0.5);
  EXPECT_DOUBLE_EQ(meanNormalForce(law, 1e-3, 0.0, h), 10.0);
  // Apart and at rest, or apart since before the sub-step's window: nothing.
  EXPECT_EQ(meanNormalForce(law, -1e-6, 0.0, h), 0.0);
  EXPECT_EQ(meanNormalForce(law, -1e-4, -1.0, h), 0.0);
  // Apart by 1e-6 and leaving at 1 m/s: in touch for the first 49 % of the window, where
  // the dashpot pulls more than the spring pushes.
  EXPECT_LT(meanNormalForce(law, -1e-6, -1.0, h), 0.0);
  // A touch that begins or ends inside the sub-step: its share.
  for (double depth : {-4e-5, -1e-5, 0.0, 1e-5, 4e-5})
    for (double rate : {1.0, -1.0, 0.3}) {
      const double exact = quadrature(law, depth, rate, h);
      EXPECT_NEAR(meanNormalForce(law, depth, rate, h), exact, 1e-4 * (std::abs(exact) + 1.0))
          << "depth " << depth << " rate " << rate;
    }
}

TEST(ContactLaw, SubStepMeanOfHertzsForce)
{
  const NormalLaw law = hertzSpringDashpot(0.4, 1e6, 1e-3, 1e-3);
  EXPECT_EQ(law.model, NormalModel::hertz);
  EXPECT_DOUBLE_EQ(law.stiffness, 4.0 / 3.0 * 1e6 * std::sqrt(1e-3));
  EXPECT_DOUBLE_EQ(law.damping, 0.4 * std::sqrt(1e-3 * law.stiffness));
  const double h = 1e-4;
  EXPECT_DOUBLE_EQ(meanNormalForce(law, 1e-4, 0.0, h), law.stiffness * 1e-6);
  EXPECT_EQ(meanNormalForce(law, -1e-4, -1.0, h), 0.0);
  for (double depth : {-4e-5, -1e-5, 0.0, 1e-5, 4e-5, 2e-4})
    for (double rate : {1.0, -1.0, 0.3}) {
      const double exact = quadrature(law, depth, rate, h);
      EXPECT_NEAR(meanNormalForce(law, depth, rate, h), exact, 1e-5 * (std::abs(exact) + 1e-3))
          << "depth " << depth << " rate " << rate;
    }
  // The spring's stiffness, dashpot and energy at an overlap.
  EXPECT_DOUBLE_EQ(normalStiffness(law, 4e-6), 1.5 * law.stiffness * 2e-3);
  EXPECT_DOUBLE_EQ(normalDamping(law, 1.6e-5), law.damping * std::pow(1.6e-5, 0.25));
  EXPECT_DOUBLE_EQ(normalEnergy(law, 4e-6), 0.4 * law.stiffness * std::pow(4e-6, 2.5));
  EXPECT_EQ(normalStiffness(law, -1e-6), 0.0);
  EXPECT_EQ(normalEnergy(law, -1e-6), 0.0);
}

// Hertz's damping ratio: alpha(e) rebounds the dimensionless impact with e (checked by an
// integration of its own, explicit Euler-Cromer at a step 20 x finer than the law's), and
// falls as e rises; the contact time's formula against the same integration undamped.
TEST(ContactLaw, HertzDampingRatioGivesTheRestitution)
{
  double previous = std::numeric_limits<double>::infinity();
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const double alpha = hertzDampingRatio(e);
    EXPECT_LT(alpha, previous);
    previous = alpha;
    double x = 0.0, v = 1.0, t = 0.0;
    const double dt = 5e-5;
    do {
      v += dt * (-x * std::sqrt(std::max(x, 0.0)) - alpha * std::pow(std::max(x, 0.0), 0.25) * v);
      x += dt * v;
      t += dt;
    } while (x > 0.0 && t < 100.0);
    EXPECT_NEAR(-v, e, 2e-4) << "e " << e << " alpha " << alpha;
  }
  EXPECT_EQ(hertzDampingRatio(1.0), 0.0);
  EXPECT_THROW(hertzDampingRatio(0.0), core::Error);
  EXPECT_THROW(hertzDampingRatio(1.5), core::Error);
  // t_c = 2.868 (m^2 / (R E*^2 v))^(1/5): with m = 1, k_h = 1, v = 1, i.e. E* = 3/4, R = 1,
  // the undamped impact x'' = -x^1.5 lasts 2.868 (1 / (9/16))^(1/5).
  double x = 0.0, v = 1.0, t = 0.0;
  const double dt = 1e-5;
  do {
    v -= dt * x * std::sqrt(std::max(x, 0.0));
    x += dt * v;
    t += dt;
  } while (x > 0.0);
  EXPECT_NEAR(hertzContactTime(0.75, 1.0, 1.0, 1.0), t, 1e-3 * t);
  EXPECT_DOUBLE_EQ(hertzEffectiveModulus(2e6, 0.5), 2e6 / 1.5);
  EXPECT_THROW(hertzSpringDashpot(0.1, 0.0, 1.0, 1.0), core::Error);
  EXPECT_THROW(hertzSpringDashpot(0.1, 1.0, -1.0, 1.0), core::Error);
}

TEST(ContactLaw, TangentialSpringSticksSlipsAndTurns)
{
  const Eigen::Vector3d n(0, 1, 0);
  const double k = 100.0, c = 2.0, h = 1e-3;
  // Sticking: the spring grows by v_t h, the force is -k xi - c v_t.
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();
  const Eigen::Vector3d vt(0.1, 0, 0);
  Eigen::Vector3d f = tangentialForce(xi, n, vt, k, c, 10.0, h);
  EXPECT_NEAR((xi - Eigen::Vector3d(1e-4, 0, 0)).norm(), 0.0, 1e-18);
  EXPECT_NEAR((f - Eigen::Vector3d(-100.0 * 1e-4 - 0.2, 0, 0)).norm(), 0.0, 1e-15);
  // Sliding: capped at the limit, against the trial force, the spring set to match.
  xi = Eigen::Vector3d(0.5, 0, 0.5);
  f = tangentialForce(xi, n, vt, k, c, 1.5, h);
  EXPECT_NEAR(f.norm(), 1.5, 1e-12);
  EXPECT_LT(f.x(), 0.0);
  EXPECT_LT(f.z(), 0.0);
  EXPECT_NEAR((-k * xi - c * vt - f).norm(), 0.0, 1e-12);
  // No friction: no force, whatever the spring.
  xi = Eigen::Vector3d(0.5, 0, 0);
  EXPECT_EQ(tangentialForce(xi, n, vt, k, c, 0.0, h).norm(), 0.0);
  // The normal turned: the spring back in the tangent plane with its length.
  xi = Eigen::Vector3d(1e-3, 0, 0);
  const Eigen::Vector3d turned = Eigen::Vector3d(0.1, 1, 0).normalized();
  f = tangentialForce(xi, turned, Eigen::Vector3d::Zero(), k, c, 10.0, h);
  EXPECT_NEAR(xi.dot(turned), 0.0, 1e-18);
  EXPECT_NEAR(xi.norm(), 1e-3, 1e-15);
}

} // namespace
} // namespace gcsph::solids
