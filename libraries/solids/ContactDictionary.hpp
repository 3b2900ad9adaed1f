#pragma once
// The `contact` block of constant/solidsDict (ContactSettings.hpp holds what it sets, the
// law is ContactLaw.hpp, the stepping DemStepper.hpp):
//
//   contact
//   {
//       default                          // required: every pair of materials
//       {
//           restitution  0.9;            // required, e in (0, 1]
//           contactTime  1e-4;           // required, t_c [s] > 0
//           friction     0.3;            // optional, mu >= 0, default 0
//           tangentialStiffnessRatio 0.2857;  // optional, k_t/k_n in (0, 1], default 2/7
//           rollingFriction 0.01;        // optional, mu_r >= 0, default 0 (ContactLaw.hpp, Rolling)
//           model        linear;         // optional, linear | hertz (ContactLaw.hpp, Hertz); hertz
//                                        // takes, instead of contactTime:
//           youngsModulus 1e7;           //   required, E [Pa] > 0
//           poissonRatio  0.3;           //   optional, nu in [0, 0.5), default 0.3
//           impactSpeed   0.1;           //   required, v [m/s] > 0: sets the sub-step
//       }
//       pairs                            // optional: overrides for pairs of materials
//       {
//           glassOnWall                  // any name, for messages
//           {
//               materials   (glass wall);    // two materials (the same one twice for a
//                                            // material against itself)
//               restitution 0.5;             // any entry of `default`; the rest from it
//           }
//       }
//       substepsPerContactTime 20;       // optional, >= 1, default 20 (DemStepper.hpp)
//       meshSphereSpacing      2e-4;     // optional [m] > 0: the spheres of triangle-mesh
//                                        // bodies (ContactShape.hpp); default per mesh
//   }
//
// A body's material is its `material` entry (default "solid"); the domain's walls are
// "wall". Without a `contact` block contact is off (ContactSettings::enabled false).
// Errors are core::FatalIOError naming the file, line and entry: unknown keys (with a
// did-you-mean hint), missing or wrong-typed entries, values out of range, a pair whose
// `materials` is not two words or names a material that no body has (the message lists
// those there are), two pairs of the same materials.
#include "core/Dictionary.hpp"
#include "solids/ContactSettings.hpp"

#include <string>
#include <vector>

namespace gcsph::solids {

// `contact` is the block; bodyMaterials the materials of the bodies, in body order
// (repeats allowed). The settings' materials are the distinct ones in first-use order,
// then "wall".
ContactSettings readContactSettings(const core::Dictionary& contact, const std::vector<std::string>& bodyMaterials);

} // namespace gcsph::solids
