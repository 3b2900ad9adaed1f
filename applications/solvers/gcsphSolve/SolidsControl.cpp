#include "SolidsControl.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "solids/SolidsDict.hpp"

#include <array>
#include <cmath>

namespace gcsph::solve {

std::optional<SolidsControl> readSolidsControl(const core::CaseDirectory& caseDir,
                                               const std::filesystem::path& startDir,
                                               const geometry::BoxDomain& domain)
{
  const std::filesystem::path dictFile = solids::solidsDictPath(caseDir);
  const std::filesystem::path stateFile = solids::solidsStatePath(startDir);
  const bool haveDict = std::filesystem::exists(dictFile), haveState = std::filesystem::exists(stateFile);
  if (!haveDict && !haveState)
    return std::nullopt;
  if (!haveState)
    throw core::Error(dictFile.string() + " exists but " + stateFile.string() +
                      " does not: the start time has no bodies (run gcsphMeshSolids and gcsphFillFluid for time 0; "
                      "a later time needs the solids file the solver writes with it)");
  if (!haveDict)
    throw core::Error(stateFile.string() + " exists but " + dictFile.string() +
                      " does not: the solver takes the gravity on the bodies from it");

  SolidsControl c;
  c.stateFile = stateFile;
  c.bodies = solids::readSolidsState(stateFile);
  const core::Dictionary d = core::Dictionary::read(dictFile);
  c.solidsDictFile = d.fileName();
  d.checkKeys({"gravity", "bodies", "contact"});
  const std::array<double, 3> g = d.get<std::array<double, 3>>("gravity");
  c.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
  if (!c.gravity.allFinite())
    throw core::FatalIOError(d.findEntry("gravity")->where, "gravity must be finite", "gravity");
  const core::Dictionary& bodies = d.subDict("bodies");
  const std::vector<std::string> names = bodies.keys();
  std::string expected;
  for (const auto& r : c.bodies)
    expected += (expected.empty() ? "" : " ") + r.body.name;
  std::string got;
  for (const auto& n : names)
    got += (got.empty() ? "" : " ") + n;
  if (got != expected)
    throw core::FatalIOError(d.findEntry("bodies")->where,
                             "the bodies (" + got + ") are not those of " + stateFile.string() + " (" + expected +
                                 ", in bodyId order): solidsDict changed after gcsphMeshSolids; run gcsphMeshSolids "
                                 "-overwrite and gcsphFillFluid -overwrite again",
                             "bodies");
  c.settings = d.settingsUsed();
  if (d.findEntry("contact")) {
    const solids::SolidsDict full = solids::readSolidsDict(d, caseDir.root());
    c.contact = solids::demScene(full, domain);
    c.settings = full.settings;
  }
  return c;
}

} // namespace gcsph::solve
