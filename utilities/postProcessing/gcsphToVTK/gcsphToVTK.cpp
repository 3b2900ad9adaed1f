// gcsphToVTK: time folders to ParaView files, as OpenFOAM's foamToVTK. For each selected
// time (default: all) the particles of every cloud (fluid, boundary, ...) go into ONE
// polydata VTK/<case>_<index>.vtp (io/ParticleVtp.hpp): vertices with every field of the
// time folder as point data and the `cloud` array (0 fluid, 1 boundary) to tell them
// apart (ParaView: Threshold on cloud). <index> is the time's position among all times
// of the case, so a later -time or -latestTime run names the same time the same way.
// VTK/<case>.pvd then lists every time of the case whose .vtp exists, so ParaView opens
// the whole series. Every file is written to a temporary and renamed.
#include "core/Banner.hpp"
#include "core/CaseDirectory.hpp"
#include "core/CommandLine.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/ParticleVtp.hpp"
#include "io/PointCloudData.hpp"
#include "io/PvdSeries.hpp"

#include <iostream>

using namespace gcsph;

namespace {

int run(int argc, char* argv[])
{
  core::CommonOptions common;
  common.times = true;
  core::CommandLine cl("gcsphToVTK",
                       "Writes the particles of each selected time (default: all) to VTK/<case>_<index>.vtp with "
                       "every field, and the series VTK/<case>.pvd, for ParaView.",
                       common);
  if (auto rc = cl.parseOrExit(argc, argv)) return *rc;

  const core::CaseDirectory caseDir(cl.casePath());
  const auto all = caseDir.times();
  if (all.empty()) throw core::Error("case " + caseDir.root().string() + " has no time folders to convert");
  std::vector<core::CaseDirectory::Time> selected;
  if (cl.timeRanges())
    selected = caseDir.selectTimes(*cl.timeRanges());
  else if (cl.latestTime())
    selected = {caseDir.latestTime()};
  else
    selected = all;
  if (cl.showBanner()) std::cout << core::Banner::collect("gcsphToVTK", caseDir.root()).str();
  core::Log log(std::cout);

  const std::string caseName = std::filesystem::weakly_canonical(std::filesystem::absolute(caseDir.root())).filename().string();
  const std::filesystem::path vtkDir = caseDir.root() / "VTK";
  const auto vtpName = [&](std::size_t index) { return caseName + "_" + std::to_string(index) + ".vtp"; };
  for (const auto& t : selected) {
    std::size_t index = 0;
    while (index < all.size() && all[index].name != t.name) ++index;
    const io::PointCloudData data = io::readPointClouds(caseDir.timePath(t.name));
    const auto file = vtkDir / vtpName(index);
    io::writeParticlesVtp(file, data);
    std::string fields;
    for (const auto& [n, v] : data.vectors) fields += " " + n;
    for (const auto& [n, v] : data.scalars) fields += " " + n;
    for (const auto& [n, v] : data.labels) fields += " " + n;
    log.info("Time " + t.name + ": " + std::to_string(data.size()) + " particles (" + std::to_string(data.cloudNames.size()) +
             " clouds), fields" + fields + " -> " + file.string());
  }
  std::vector<io::PvdEntry> series;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (std::filesystem::exists(vtkDir / vtpName(k))) series.push_back({all[k].value, vtpName(k)});
  const auto pvd = vtkDir / (caseName + ".pvd");
  io::writePvd(pvd, series);
  log.info("Series of " + std::to_string(series.size()) + " times -> " + pvd.string());
  log.info("End");
  return 0;
}

}  // namespace

int main(int argc, char* argv[])
{
  return core::runMain(argc, argv, run);
}
