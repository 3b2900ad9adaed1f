#pragma once
// The contact parameters of a case, per pair of materials (constant/solidsDict's `contact`
// block, read by ContactDictionary.hpp; the law they set: ContactLaw.hpp).
//
// Every body has a material (its `material` entry, default "solid"); the domain's walls
// are the material "wall". A pair of materials takes the `default` parameters with the
// overrides of the pair's own block, if it has one.
#include <string>
#include <vector>

namespace gcsph::solids {

inline constexpr const char* defaultBodyMaterial = "solid";
inline constexpr const char* wallMaterial = "wall";

// One pair of materials.
struct ContactParameters {
  double restitution = 0.9;  // e in (0, 1]: normal rebound speed / approach speed
  double contactTime = 1e-4; // t_c > 0 [s]: how long a collision lasts (the normal half period; linear)
  double friction = 0.0;     // mu >= 0: Coulomb's |F_t| <= mu F_n
  // k_t / k_n in (0, 1]; the tangential dashpot is c_t = (k_t / k_n) c_n. 2/7 makes the
  // tangential oscillation of a sphere's contact as long and as damped as the normal one.
  double tangentialStiffnessRatio = 2.0 / 7.0;
  // mu_r >= 0: rolling friction, |M_r| <= mu_r R F_n (ContactLaw.hpp, Rolling); 0: none.
  double rollingFriction = 0.0;
  // The normal law (ContactLaw.hpp): linear from e and t_c, or Hertz's from e, E, nu; a
  // Hertz pair's sub-step follows from its contact time at impactSpeed.
  bool hertz = false;
  double youngsModulus = 0.0;  // E > 0 [Pa] (hertz)
  double poissonRatio = 0.3;   // nu in [0, 0.5) (hertz)
  double impactSpeed = 0.0;    // v > 0 [m/s]: the fastest impact the sub-step resolves (hertz)
};

struct ContactSettings {
  bool enabled = false;                 // false: no contact block, bodies pass through each other
  std::vector<std::string> materials;   // index = material id; holds wallMaterial
  std::vector<ContactParameters> table; // materials.size()^2, symmetric
  // Sub-steps per contact time: the DEM sub-step is the shortest t_c / this (DemStepper.hpp).
  int substepsPerContactTime = 20;
  // The surface spheres' spacing of triangle-mesh bodies (ContactShape.hpp); 0: each mesh's
  // defaultMeshSphereSpacing.
  double meshSphereSpacing = 0.0;

  // The id of `name`; core::Error listing the materials when there is none.
  int material(const std::string& name) const;
  const ContactParameters& parameters(int a, int b) const { return table[a * materials.size() + b]; }
  // Enabled, the materials "solid" and "wall", every pair with `p`.
  static ContactSettings uniform(const ContactParameters& p);
};

} // namespace gcsph::solids
