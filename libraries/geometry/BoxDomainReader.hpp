#pragma once
// Reading the box domain and the fluid regions from a case's dictionaries:
//   system/particleDict:          domain { min (..); max (..); }  delta0 x;
//                                 fluidRegions { <name> { type box; min (..); max (..); U (..); packing n; } }
//                                 (etc/particleDict annotates every entry)
//   constant/boundaryConditions:  xMin { type noSlip | movingWall | symmetry | periodic; U (..); } ...
// Unknown keys, missing faces and wrong types are FatalIOErrors naming file, line, keyword.
#include "core/Dictionary.hpp"
#include "geometry/BoxDomain.hpp"
#include "geometry/BoxLattice.hpp"

#include <vector>

namespace gcsph::geometry {

// Every top-level key of system/particleDict is one of those gcsphFillFluid reads (domain,
// delta0, fluidRegions, writeFormat, disorder, disorderSeed, wallImages): the tools that
// read the file (gcsphFillFluid, gcsphMeshSolids) check it alike. FatalIOError otherwise.
void checkParticleDictKeys(const core::Dictionary& particleDict);

// The domain box of particleDict with the face conditions of boundaryConditions.
BoxDomain readBoxDomain(const core::Dictionary& particleDict, const core::Dictionary& boundaryConditions);

// The fluid regions of particleDict (at least one).
std::vector<BoxRegion> readFluidRegions(const core::Dictionary& particleDict);

}  // namespace gcsph::geometry
