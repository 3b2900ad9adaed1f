#pragma once
// <time>/contacts: what a DEM state holds beside the bodies' states of <time>/solids, so that
// a run restarted while bodies touch continues bit for bit (DemStepper.hpp: the stepping
// reads the last two contact evaluations' loads and the sub-step between them;
// ContactHistory.hpp: the tangential springs). Written at every write of a run with
// contact, beside <time>/solids; an OpenFOAM dictionary:
//
//   previousSubstep 1e-05;              // s between the last two evaluations (0: none yet)
//   loads                               // per body, in bodyId order: world, about the centre
//   {
//       leading { force (..); moment (..); previousForce (..); previousMoment (..); }
//       trailing { ... }
//   }
//   springs                             // one per touching contact, in key order
//   {
//       spring0 { first leading; second trailing; features (3 5); spring (x y z); rolling (x y z); }
//       spring1 { wall yMin; second trailing; features (0 2); spring (x y z); }
//   }
//
// (`first` a body, or `wall` a domain face; features: ContactGeometry's featureA,
// featureB; rolling: the rolling spring theta_r, only where it is not zero). Numbers in the shortest form that reads back to the same double.
//
// The reader checks the file against the scene and throws core::FatalIOError naming the
// file and line: a body of the scene missing or one it does not have, bodies out of order,
// a wall it does not have, a spring naming neither or both of `first` and `wall`, a
// negative previousSubstep, features that are not two integers, two springs of the same
// contact (and, as every dictionary read, a non-finite number).
#include "solids/DemStepper.hpp"

#include <filesystem>
#include <string_view>

namespace gcsph::solids {

// <timeDir>/contacts.
std::filesystem::path contactStatePath(const std::filesystem::path& timeDir);

// Writes `state`'s loads, previous sub-step and springs (to a temporary name, then renamed).
// core::Error for a value that is not finite or a state that is not of the scene.
void writeContactState(const std::filesystem::path& file, const DemScene& scene, const DemState& state,
                       std::string_view timeName);

// Reads `file` into `state`, a state of `scene` at the file's time (DemStepper::start made
// it): its contact loads, previous loads, previous sub-step and springs become the file's,
// and its contact records are cleared (start() evaluated them with new springs; the
// contact log's rows at that time are those of the run that wrote the file).
void readContactState(const std::filesystem::path& file, const DemScene& scene, DemState& state);

// readContactState of <timeDir>/contacts when the file exists (a run that started at an
// older time folder, or before contact was switched on, has none: its springs start at
// zero); whether it did.
bool restoreContactState(const std::filesystem::path& timeDir, const DemScene& scene, DemState& state);

} // namespace gcsph::solids
