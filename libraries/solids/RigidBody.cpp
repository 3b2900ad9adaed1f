#include "solids/RigidBody.hpp"

#include "core/Error.hpp"

#include <algorithm>

namespace gcsph::solids {

PrescribedVelocity prescribedAt(const PrescribedMotion& motion, double t, const std::string& body)
{
  const std::size_t n = motion.times.size();
  if (n == 0)
    throw core::Error("body '" + body + "': the prescribed motion has no rows");
  if (motion.velocity.size() != n || motion.angularVelocity.size() != n)
    throw core::Error("body '" + body + "': the prescribed motion's time, velocity and angular velocity columns differ in length");
  for (std::size_t i = 1; i < n; ++i)
    if (!(motion.times[i] > motion.times[i - 1]))
      throw core::Error("body '" + body + "': the prescribed motion's times must strictly increase (row " +
                        std::to_string(i) + ")");
  if (n == 1 || t <= motion.times.front())
    return {motion.velocity.front(), motion.angularVelocity.front()};
  if (t >= motion.times.back())
    return {motion.velocity.back(), motion.angularVelocity.back()};
  const auto hi = std::size_t(std::upper_bound(motion.times.begin(), motion.times.end(), t) - motion.times.begin());
  const std::size_t lo = hi - 1;
  const double w = (t - motion.times[lo]) / (motion.times[hi] - motion.times[lo]);
  return {(1 - w) * motion.velocity[lo] + w * motion.velocity[hi],
          (1 - w) * motion.angularVelocity[lo] + w * motion.angularVelocity[hi]};
}

std::string motionName(BodyMotion m)
{
  switch (m) {
  case BodyMotion::free: return "free";
  case BodyMotion::fixed: return "fixed";
  case BodyMotion::prescribed: return "prescribed";
  }
  return "?";
}

BodyMotion motionFromName(const std::string& name)
{
  for (const BodyMotion m : {BodyMotion::free, BodyMotion::fixed, BodyMotion::prescribed})
    if (motionName(m) == name)
      return m;
  throw core::Error("unknown motion '" + name + "': expected free, fixed or prescribed");
}

}  // namespace gcsph::solids
