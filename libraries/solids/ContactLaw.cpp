#include "solids/ContactLaw.hpp"

#include "core/Error.hpp"
#include "solids/DictionaryLookup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gcsph::solids {

double effectiveMass(double ma, double mb)
{
  if (std::isinf(ma))
    return mb;
  if (std::isinf(mb))
    return ma;
  return ma * mb / (ma + mb);
}

NormalLaw linearSpringDashpot(double restitution, double contactTime, double effectiveMass)
{
  using detail::number;
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw core::Error("contact law: the restitution coefficient must be in (0, 1], got " + number(restitution));
  if (!(contactTime > 0.0) || !std::isfinite(contactTime))
    throw core::Error("contact law: the contact time must be positive and finite, got " + number(contactTime));
  if (!(effectiveMass > 0.0) || !std::isfinite(effectiveMass))
    throw core::Error("contact law: the effective mass must be positive and finite, got " + number(effectiveMass));
  const double lnE = std::log(restitution);
  const double pi = std::numbers::pi;
  return {NormalModel::linear, effectiveMass * (pi * pi + lnE * lnE) / (contactTime * contactTime),
          -2.0 * effectiveMass * lnE / contactTime};
}

namespace {

// The restitution of x'' + alpha x^(1/4) x' + x^(3/2) = 0 from x = 0, x' = 1: -x' where x
// comes back to 0 (RK4; the crossing interpolated linearly within the last step).
double hertzRestitution(double alpha)
{
  const auto rate = [alpha](double x, double v) {
    const double xp = std::max(x, 0.0);
    return -xp * std::sqrt(xp) - alpha * std::sqrt(std::sqrt(xp)) * v;
  };
  const double dt = 1e-3;
  double x = 0.0, v = 1.0;
  for (long k = 0; k < 2000000; ++k) {
    const double k1x = v, k1v = rate(x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = rate(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = rate(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = rate(x + dt * k3x, v + dt * k3v);
    const double xn = x + dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double vn = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (k > 0 && xn <= 0.0) {
      const double f = x / (x - xn); // of the step where x reaches 0
      return -(v + f * (vn - v));
    }
    x = xn;
    v = vn;
  }
  return 0.0; // not back within tau = 2000: as good as no rebound
}

} // namespace

double hertzDampingRatio(double restitution)
{
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw core::Error("contact law (Hertz): the restitution coefficient must be in (0, 1], got " +
                      detail::number(restitution));
  if (restitution == 1.0)
    return 0.0;
  // e(alpha) falls from 1 at alpha = 0: bracket, then bisect to 1e-9 in e.
  double lo = 0.0, hi = 1.0;
  while (hertzRestitution(hi) > restitution)
    hi *= 2.0;
  for (int k = 0; k < 60 && hi - lo > 1e-12 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (hertzRestitution(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

NormalLaw hertzSpringDashpot(double dampingRatio, double effectiveModulus, double effectiveRadius, double effectiveMass)
{
  using detail::number;
  if (!(effectiveModulus > 0.0) || !std::isfinite(effectiveModulus))
    throw core::Error("contact law (Hertz): the effective modulus must be positive and finite, got " +
                      number(effectiveModulus));
  if (!(effectiveRadius > 0.0) || !std::isfinite(effectiveRadius))
    throw core::Error("contact law (Hertz): the effective radius must be positive and finite, got " +
                      number(effectiveRadius));
  if (!(effectiveMass > 0.0) || !std::isfinite(effectiveMass))
    throw core::Error("contact law (Hertz): the effective mass must be positive and finite, got " +
                      number(effectiveMass));
  const double k = 4.0 / 3.0 * effectiveModulus * std::sqrt(effectiveRadius);
  return {NormalModel::hertz, k, dampingRatio * std::sqrt(effectiveMass * k)};
}

double hertzEffectiveModulus(double youngsModulus, double poissonRatio)
{
  return youngsModulus / (2.0 * (1.0 - poissonRatio * poissonRatio));
}

double hertzContactTime(double effectiveModulus, double effectiveRadius, double effectiveMass, double speed)
{
  return 2.868 * std::pow(effectiveMass * effectiveMass /
                              (effectiveRadius * effectiveModulus * effectiveModulus * speed),
                          0.2);
}

double normalStiffness(const NormalLaw& law, double depth)
{
  if (law.model == NormalModel::linear)
    return law.stiffness;
  return depth > 0.0 ? 1.5 * law.stiffness * std::sqrt(depth) : 0.0;
}

double normalDamping(const NormalLaw& law, double depth)
{
  if (law.model == NormalModel::linear)
    return law.damping;
  return depth > 0.0 ? law.damping * std::sqrt(std::sqrt(depth)) : 0.0;
}

double normalEnergy(const NormalLaw& law, double depth)
{
  if (law.model == NormalModel::linear)
    return 0.5 * law.stiffness * depth * depth;
  return depth > 0.0 ? 0.4 * law.stiffness * depth * depth * std::sqrt(depth) : 0.0;
}

double meanNormalForce(const NormalLaw& law, double depth, double depthRate, double h)
{
  // The part [a, b] of [-h/2, h/2] where depth + depthRate s > 0.
  double a = -0.5 * h, b = 0.5 * h;
  if (depthRate > 0.0)
    a = std::max(a, -depth / depthRate);
  else if (depthRate < 0.0)
    b = std::min(b, -depth / depthRate);
  else if (!(depth > 0.0))
    return 0.0;
  if (!(b > a))
    return 0.0;
  const double length = b - a;
  if (law.model == NormalModel::hertz) {
    // int_a^b (k_h delta^(3/2) + c_h delta^(1/4) delta') ds / h, delta(s) = depth + rate s
    const double da = std::max(depth + depthRate * a, 0.0), db = std::max(depth + depthRate * b, 0.0);
    const auto pow52 = [](double d) { return d * d * std::sqrt(d); };
    const auto pow54 = [](double d) { return d * std::sqrt(std::sqrt(d)); };
    const double spring = depthRate != 0.0 ? 0.4 * (pow52(db) - pow52(da)) / depthRate : depth * std::sqrt(depth) * length;
    return (law.stiffness * spring + law.damping * 0.8 * (pow54(db) - pow54(da))) / h;
  }
  // int_a^b (k (depth + rate s) + c rate) ds / h
  return (law.stiffness * (depth * length + 0.5 * depthRate * (b * b - a * a)) + law.damping * depthRate * length) / h;
}

Eigen::Vector3d tangentialForce(Eigen::Vector3d& spring, const Eigen::Vector3d& n, const Eigen::Vector3d& vt,
                                double stiffness, double damping, double frictionLimit, double h)
{
  // Keep the spring in the tangent plane as the normal turns, with its length.
  const double length = spring.norm();
  spring -= spring.dot(n) * n;
  const double projected = spring.norm();
  if (projected > 0.0)
    spring *= length / projected;
  spring += vt * h;
  Eigen::Vector3d f = -stiffness * spring - damping * vt;
  const double magnitude = f.norm();
  if (magnitude > frictionLimit) {
    f *= frictionLimit / magnitude;
    spring = -(f + damping * vt) / stiffness;
  }
  return f;
}

} // namespace gcsph::solids
