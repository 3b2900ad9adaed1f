#pragma once
// The rows of the contact log (io/ContactLog.hpp) for a DEM state: one per contact that
// overlaps at the state's time, in the state's order (walls, then body pairs), named by the
// scene's bodies and walls (wall:<face>).
#include "io/ContactLog.hpp"
#include "solids/DemStepper.hpp"

#include <vector>

namespace gcsph::solids {

// The rows of the state's touching contacts at `time` (a solver's write time, which the
// sub-steps' sum of h may miss by round-off: a write's contact rows and series rows then
// carry one number).
std::vector<io::ContactLogRow> contactLogRows(const DemScene& scene, const DemState& state, double time);

} // namespace gcsph::solids
