#include "solids/PrescribedMotionCalculus.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace gcsph::solids {

PrescribedVelocity prescribedRateAt(const PrescribedMotion& motion, double t, const std::string& body)
{
  prescribedAt(motion, t, body);  // checks the table
  const auto& ts = motion.times;
  const std::size_t n = ts.size();
  if (n == 1 || t < ts.front() || t >= ts.back())
    return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const auto hi = std::size_t(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  const std::size_t lo = hi - 1;
  const double span = ts[hi] - ts[lo];
  return {(motion.velocity[hi] - motion.velocity[lo]) / span,
          (motion.angularVelocity[hi] - motion.angularVelocity[lo]) / span};
}

PrescribedVelocity prescribedIntegral(const PrescribedMotion& motion, double t0, double t1, const std::string& body)
{
  if (!(t1 >= t0) || !std::isfinite(t0) || !std::isfinite(t1))
    throw core::Error("body '" + body + "': cannot integrate the prescribed motion from t = " + std::to_string(t0) +
                      " to t = " + std::to_string(t1));
  PrescribedVelocity sum{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double a = t0;
  PrescribedVelocity va = prescribedAt(motion, a, body);
  // The velocity is linear between consecutive break points (t0, the rows inside, t1), so
  // the trapezoidal rule is exact on each piece.
  const auto first = std::upper_bound(motion.times.begin(), motion.times.end(), t0);
  for (auto it = first; it != motion.times.end() && *it < t1; ++it) {
    const PrescribedVelocity vb = prescribedAt(motion, *it, body);
    sum.velocity += 0.5 * (*it - a) * (va.velocity + vb.velocity);
    sum.angularVelocity += 0.5 * (*it - a) * (va.angularVelocity + vb.angularVelocity);
    a = *it;
    va = vb;
  }
  const PrescribedVelocity vb = prescribedAt(motion, t1, body);
  sum.velocity += 0.5 * (t1 - a) * (va.velocity + vb.velocity);
  sum.angularVelocity += 0.5 * (t1 - a) * (va.angularVelocity + vb.angularVelocity);
  return sum;
}

}  // namespace gcsph::solids
