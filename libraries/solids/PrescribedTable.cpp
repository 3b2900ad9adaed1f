#include "solids/PrescribedTable.hpp"
#include "solids/DictionaryLookup.hpp"

#include "core/Error.hpp"

#include <cmath>

namespace gcsph::solids {

using detail::scoped;

namespace {

std::vector<Eigen::Vector3d> vectors(const core::Dictionary& d, const char* key)
{
  std::vector<Eigen::Vector3d> out;
  for (const auto& a : d.get<std::vector<std::array<double, 3>>>(key)) out.emplace_back(a[0], a[1], a[2]);
  return out;
}

std::vector<std::array<double, 3>> arrays(const std::vector<Eigen::Vector3d>& v)
{
  std::vector<std::array<double, 3>> out;
  for (const auto& x : v) out.push_back({x.x(), x.y(), x.z()});
  return out;
}

}  // namespace

PrescribedMotion readPrescribedMotion(const core::Dictionary& d, const std::string& body)
{
  PrescribedMotion m;
  m.times = d.get<std::vector<double>>("times");
  m.velocity = vectors(d, "velocity");
  m.angularVelocity = vectors(d, "angularVelocity");
  for (const char* key : {"velocity", "angularVelocity"}) {
    const std::size_t n = std::string(key) == "velocity" ? m.velocity.size() : m.angularVelocity.size();
    if (n != m.times.size())
      throw core::FatalIOError(d.findEntry(key)->where,
                               "body '" + body + "': " + std::to_string(n) + " " + key + " values for " +
                                   std::to_string(m.times.size()) + " times (one per time)",
                               scoped(d, key));
  }
  try {
    prescribedAt(m, 0.0, body);  // checks: rows, strictly increasing times
  } catch (const core::Error& e) {
    throw core::FatalIOError(d.findEntry("times")->where, e.what(), scoped(d, "times"));
  }
  return m;
}

void writePrescribedMotion(core::Dictionary& d, const PrescribedMotion& motion, const std::string& body)
{
  if (motion.velocity.size() != motion.times.size() || motion.angularVelocity.size() != motion.times.size())
    throw core::Error("body '" + body + "': the prescribed motion's columns differ in length");
  try {
    d.set("times", motion.times);
    d.set("velocity", arrays(motion.velocity));
    d.set("angularVelocity", arrays(motion.angularVelocity));
  } catch (const core::Error& e) {
    throw core::Error("body '" + body + "': cannot write its prescribed motion: " + e.what());
  }
}

}  // namespace gcsph::solids
