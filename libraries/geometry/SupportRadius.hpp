#pragma once
// The support factor of a case (system/sphSchemes `support`, R = support delta0; the
// solver's default 3 where the case has no sphSchemes or no such key), for the
// pre-processing that places mirror images within R of the symmetry planes
// (gcsphMeshSolids: solids/SymmetryPlaneImages.hpp).
// A non-positive or non-numeric value is a FatalIOError naming the file and line.
#include "core/CaseDirectory.hpp"

namespace gcsph::geometry {

double readSupportFactor(const core::CaseDirectory& caseDir);

}  // namespace gcsph::geometry
