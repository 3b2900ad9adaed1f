#include "solids/ContactDictionary.hpp"

#include "core/Error.hpp"
#include "solids/DictionaryLookup.hpp"

#include <algorithm>
#include <cmath>

namespace gcsph::solids {

using detail::number;
using detail::scoped;
using detail::whereOf;

namespace {

void require(const core::Dictionary& d, const std::string& key, double value, bool ok, const std::string& range)
{
  if (!ok)
    throw core::FatalIOError(whereOf(d, key), "contact: " + key + " = " + number(value) + " must be " + range,
                             scoped(d, key));
}

// The parameters of `d` over `base`; restitution and contactTime required where `required`.
ContactParameters readParameters(const core::Dictionary& d, const ContactParameters& base, bool required)
{
  ContactParameters p = base;
  p.hertz = d.getEnumOrDefault("model", {"linear", "hertz"}, base.hertz ? "hertz" : "linear") == "hertz";
  p.restitution = required ? d.get<double>("restitution") : d.getOrDefault("restitution", base.restitution);
  if (p.hertz) {
    // Hertz: E, nu and the impact speed instead of t_c (ContactLaw.hpp, Hertz).
    if (d.found("contactTime"))
      throw core::FatalIOError(whereOf(d, "contactTime"),
                               "contact: contactTime is for the linear model; Hertz's contact time follows from "
                               "youngsModulus, poissonRatio, the bodies and impactSpeed",
                               scoped(d, "contactTime"));
    const bool fresh = !base.hertz; // a pair that switches to Hertz gives all of its own
    p.youngsModulus = fresh ? d.get<double>("youngsModulus") : d.getOrDefault("youngsModulus", base.youngsModulus);
    p.poissonRatio = d.getOrDefault("poissonRatio", base.poissonRatio);
    p.impactSpeed = fresh ? d.get<double>("impactSpeed") : d.getOrDefault("impactSpeed", base.impactSpeed);
    require(d, "youngsModulus", p.youngsModulus, p.youngsModulus > 0.0,
            "positive (Young's modulus in Pa)");
    require(d, "poissonRatio", p.poissonRatio, p.poissonRatio >= 0.0 && p.poissonRatio < 0.5, "in [0, 0.5)");
    require(d, "impactSpeed", p.impactSpeed, p.impactSpeed > 0.0,
            "positive (the fastest impact in m/s: it sets the sub-step)");
  } else {
    for (const char* key : {"youngsModulus", "poissonRatio", "impactSpeed"})
      if (d.found(key))
        throw core::FatalIOError(whereOf(d, key),
                                 std::string("contact: ") + key + " is for the Hertz model: give model hertz; too",
                                 scoped(d, key));
    p.contactTime = required || base.hertz ? d.get<double>("contactTime")
                                           : d.getOrDefault("contactTime", base.contactTime);
  }
  p.friction = d.getOrDefault("friction", base.friction);
  p.tangentialStiffnessRatio = d.getOrDefault("tangentialStiffnessRatio", base.tangentialStiffnessRatio);
  p.rollingFriction = d.getOrDefault("rollingFriction", base.rollingFriction);
  require(d, "restitution", p.restitution, p.restitution > 0.0 && p.restitution <= 1.0,
          "in (0, 1] (the normal rebound speed over the approach speed)");
  if (!p.hertz)
    require(d, "contactTime", p.contactTime, p.contactTime > 0.0, "positive (seconds a collision lasts)");
  require(d, "friction", p.friction, p.friction >= 0.0, "zero or positive (Coulomb's coefficient)");
  require(d, "tangentialStiffnessRatio", p.tangentialStiffnessRatio,
          p.tangentialStiffnessRatio > 0.0 && p.tangentialStiffnessRatio <= 1.0, "in (0, 1] (k_t / k_n)");
  require(d, "rollingFriction", p.rollingFriction, p.rollingFriction >= 0.0,
          "zero or positive (|M_r| <= rollingFriction R F_n)");
  return p;
}

} // namespace

ContactSettings readContactSettings(const core::Dictionary& contact, const std::vector<std::string>& bodyMaterials)
{
  contact.checkKeys({"default", "pairs", "substepsPerContactTime", "meshSphereSpacing"});
  ContactSettings s;
  s.enabled = true;
  for (const auto& m : bodyMaterials)
    if (std::find(s.materials.begin(), s.materials.end(), m) == s.materials.end())
      s.materials.push_back(m);
  s.materials.push_back(wallMaterial);
  const std::size_t n = s.materials.size();

  if (!contact.found("default"))
    throw core::FatalIOError(contact.where(),
                             "contact: no `default` block; give one, e.g. default { restitution 0.9; contactTime 1e-4; "
                             "friction 0.3; }",
                             scoped(contact, "default"));
  const core::Dictionary& base = contact.subDict("default");
  base.checkKeys({"model", "restitution", "contactTime", "youngsModulus", "poissonRatio", "impactSpeed", "friction",
                  "tangentialStiffnessRatio", "rollingFriction"});
  const ContactParameters defaults = readParameters(base, ContactParameters{}, true);
  s.table.assign(n * n, defaults);

  s.substepsPerContactTime = contact.getOrDefault("substepsPerContactTime", 20);
  if (s.substepsPerContactTime < 1)
    throw core::FatalIOError(whereOf(contact, "substepsPerContactTime"),
                             "contact: substepsPerContactTime = " + std::to_string(s.substepsPerContactTime) +
                                 " must be at least 1 (20 resolves a collision to about 1 %)",
                             scoped(contact, "substepsPerContactTime"));
  if (contact.found("meshSphereSpacing")) {
    s.meshSphereSpacing = contact.get<double>("meshSphereSpacing");
    require(contact, "meshSphereSpacing", s.meshSphereSpacing, s.meshSphereSpacing > 0.0,
            "positive (the spacing of a mesh's surface spheres, in metres)");
  }

  if (!contact.found("pairs"))
    return s;
  const core::Dictionary& pairs = contact.subDict("pairs");
  std::vector<std::string> setBy(n * n);
  std::string known;
  for (const auto& m : s.materials)
    known += (known.empty() ? "" : ", ") + m;
  for (const std::string& name : pairs.keys()) {
    if (!pairs.isDict(name))
      throw core::FatalIOError(pairs.findEntry(name)->where,
                               "contact: pair '" + name +
                                   "' must be a dictionary { materials (a b); restitution ...; }",
                               scoped(pairs, name));
    const core::Dictionary& p = pairs.subDict(name);
    p.checkKeys({"materials", "model", "restitution", "contactTime", "youngsModulus", "poissonRatio", "impactSpeed",
                 "friction", "tangentialStiffnessRatio", "rollingFriction"});
    const auto materials = p.get<std::vector<std::string>>("materials");
    if (materials.size() != 2)
      throw core::FatalIOError(whereOf(p, "materials"),
                               "contact: pair '" + name +
                                   "': materials must name two materials, e.g. (glass wall); got " +
                                   std::to_string(materials.size()),
                               scoped(p, "materials"));
    int id[2];
    for (int k = 0; k < 2; ++k) {
      const auto it = std::find(s.materials.begin(), s.materials.end(), materials[k]);
      if (it == s.materials.end())
        throw core::FatalIOError(whereOf(p, "materials"),
                                 "contact: pair '" + name + "': no body has the material '" + materials[k] +
                                     "' (the materials are: " + known + ")",
                                 scoped(p, "materials"));
      id[k] = static_cast<int>(it - s.materials.begin());
    }
    const std::size_t ab = id[0] * n + id[1], ba = id[1] * n + id[0];
    if (!setBy[ab].empty())
      throw core::FatalIOError(whereOf(p, "materials"),
                               "contact: pair '" + name + "': the materials (" + materials[0] + " " + materials[1] +
                                   ") are already set by pair '" + setBy[ab] + "'",
                               scoped(p, "materials"));
    s.table[ab] = s.table[ba] = readParameters(p, defaults, false);
    setBy[ab] = setBy[ba] = name;
  }
  return s;
}

} // namespace gcsph::solids
