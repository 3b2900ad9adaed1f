#pragma once
// What a contact carries from one sub-step to the next: its tangential spring (ContactLaw.hpp,
// Cundall-Strack's xi) and its rolling spring (theta_r, with rolling friction), named by the two bodies and their touching features. An entry lives
// while its contact overlaps: the first sub-step without the contact drops it (the spring
// resets on separation) and a new touch starts from zero. It is kept across fluid steps in
// DemState (DemStepper.hpp), sorted by key so that a run is deterministic.
#include <Eigen/Core>
#include <compare>
#include <vector>

namespace gcsph::solids {

struct ContactKey {
  int first = 0;    // body index, or -1 - wall index for a wall
  int second = 0;   // body index
  int featureA = 0; // ContactGeometry::featureA, featureB
  int featureB = 0;
  auto operator<=>(const ContactKey&) const = default;
};

struct ContactHistoryEntry {
  ContactKey key;
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();  // xi, world frame [m]
  Eigen::Vector3d rolling = Eigen::Vector3d::Zero(); // theta_r, world frame [rad] (rolling friction)
};

using ContactHistory = std::vector<ContactHistoryEntry>; // sorted by key

} // namespace gcsph::solids
