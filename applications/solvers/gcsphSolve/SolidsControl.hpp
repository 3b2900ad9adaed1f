#pragma once
// The rigid bodies of a gcsphSolve run (issue 5): what the start time folder holds of them,
// <start>/solids (solids/SolidsState.hpp: motion, mass properties, state, the last loads,
// prescribed tables), and constant/solidsDict's `gravity` (the g of (28) on the solids;
// solids/SolidsDict.hpp documents the file). The bodies' definitions come from the time
// folder, so that a restart continues from exactly what was written; of constant/solidsDict
// only `gravity` is read, and its body names must be those of <start>/solids, in order
// (the shapes were checked by gcsphMeshSolids and gcsphFillFluid; the solver never needs
// them, so it runs without assimp on a mesh body too). With a `contact` block (issue 6)
// the whole of constant/solidsDict is read (solids/SolidsDict.hpp) and the bodies' DEM
// scene built from it (solids::demScene: contact shapes, materials, the domain's walls);
// a mesh body then needs assimp.
#include "core/CaseDirectory.hpp"
#include "core/DictionarySettingUsed.hpp"
#include "geometry/BoxDomain.hpp"
#include "solids/DemStepper.hpp"
#include "solids/SolidsState.hpp"

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gcsph::solve {

struct SolidsControl {
  std::vector<solids::BodyRecord> bodies; // bodyId = index
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  std::filesystem::path stateFile;         // <start>/solids
  std::string solidsDictFile;              // constant/solidsDict, as read
  std::vector<core::SettingUsed> settings; // of constant/solidsDict
  std::optional<solids::DemScene> contact; // with a contact block
};

// Nothing when neither <startDir>/solids nor constant/solidsDict exists (a fluid-only
// case). Throws core::Error when only one of them exists, and core::FatalIOError naming
// constant/solidsDict's file and line for an unknown key, a missing or non-finite gravity,
// or body names other than those of <startDir>/solids; what readSolidsState throws; with
// contact, what readSolidsDict and demScene throw. `domain`: the case's box (the walls).
std::optional<SolidsControl> readSolidsControl(const core::CaseDirectory& caseDir,
                                               const std::filesystem::path& startDir,
                                               const geometry::BoxDomain& domain);

} // namespace gcsph::solve
