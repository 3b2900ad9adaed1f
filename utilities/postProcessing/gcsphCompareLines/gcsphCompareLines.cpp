// gcsphCompareLines: sampled lines (gcsphSample's postProcessing/sample/<time>/<line>.xy)
// against reference tables (etc/referenceData/, io/ReferenceTable.hpp), as set out in
// system/compareLinesDict (io/LineComparison.hpp). For each selected time (default: the
// latest) and comparison, the sample is interpolated linearly at the reference abscissae
// (io/ProfileComparison.hpp) and one line is printed:
//   line <sample line> field <column> maxDeviation <x> meanDeviation <y>
// with deviation = |value - reference| / scale; the points go to
// postProcessing/compareLines/<time>/<comparison>.dat (abscissa reference sampled
// deviation). With -tolerance X the exit code is 1 when any maxDeviation exceeds X.
// Reference files are looked for in the case, -referenceDir, $GCSPH_ROOT/etc/referenceData
// and the source tree's etc/referenceData, in that order.
#include "core/Banner.hpp"
#include "core/CaseDirectory.hpp"
#include "core/CommandLine.hpp"
#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "io/LineComparison.hpp"
#include "io/ProfileComparison.hpp"
#include "io/ReferenceTable.hpp"
#include "io/Table.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>

using namespace gcsph;

namespace {

std::string sci(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4e", v);
  return buf;
}

int run(int argc, char* argv[])
{
  core::CommonOptions common;
  common.times = true;
  core::CommandLine cl("gcsphCompareLines",
                       "Compares sampled lines (gcsphSample) with reference data as set out in "
                       "system/compareLinesDict: max and mean deviation per line, postProcessing/compareLines/<time>/.",
                       common);
  core::po::options_description own("gcsphCompareLines options");
  own.add_options()("dict", core::po::value<std::string>()->default_value("system/compareLinesDict"),
                    "the comparison dictionary, relative to the case")(
      "tolerance", core::po::value<double>(), "exit 1 if any maxDeviation exceeds this")(
      "referenceDir", core::po::value<std::string>(), "a folder to look for reference files in (after the case)");
  cl.addOptions(own);
  if (auto rc = cl.parseOrExit(argc, argv)) return *rc;

  const core::CaseDirectory caseDir(cl.casePath());
  double tolerance = -1;
  if (cl.given("tolerance")) {
    tolerance = cl.get<double>("tolerance");
    if (!(tolerance >= 0)) throw core::Error("-tolerance must be >= 0, found " + std::to_string(tolerance));
  }
  std::vector<core::CaseDirectory::Time> times;
  if (cl.timeRanges())
    times = caseDir.selectTimes(*cl.timeRanges());
  else
    times = {caseDir.latestTime()};
  if (cl.showBanner()) std::cout << core::Banner::collect("gcsphCompareLines", caseDir.root()).str();
  core::Log log(std::cout);

  std::vector<std::filesystem::path> searchDirs;
  if (cl.given("referenceDir")) searchDirs.emplace_back(cl.get<std::string>("referenceDir"));
  if (const char* root = std::getenv("GCSPH_ROOT")) searchDirs.push_back(std::filesystem::path(root) / "etc/referenceData");
  searchDirs.emplace_back(GCSPH_REFERENCE_DATA_DIR);

  const auto dict = core::Dictionary::read(caseDir.root() / cl.get<std::string>("dict"));
  const auto comparisons = io::readLineComparisons(dict);
  log.settings("Settings of " + cl.get<std::string>("dict"), dict.settingsUsed());
  // Read every reference first: a bad one fails before any output is written.
  std::vector<io::ReferenceSection> references;
  std::vector<std::filesystem::path> referenceFiles;
  for (const auto& c : comparisons) {
    referenceFiles.push_back(io::resolveReferenceFile(c.reference, caseDir.root(), searchDirs));
    references.push_back(io::readReferenceSection(referenceFiles.back(), c.section));
  }

  double worst = 0;
  std::string worstName;
  for (const auto& time : times) {
    log.info("Time " + time.name);
    const auto sampleDir = caseDir.root() / "postProcessing" / "sample" / time.name;
    const auto outDir = caseDir.root() / "postProcessing" / "compareLines" / time.name;
    for (std::size_t k = 0; k < comparisons.size(); ++k) {
      const io::LineComparison& c = comparisons[k];
      const auto sampleFile = sampleDir / (c.line + ".xy");
      if (!std::filesystem::exists(sampleFile))
        throw core::Error("comparison '" + c.name + "' (" + c.where.str() + "): " + sampleFile.string() +
                          " does not exist; run gcsphSample -time " + time.name + " first");
      const io::Table sample = io::readTable(sampleFile);
      const auto x = sample.values(sample.column(c.abscissa, sampleFile.string()));
      const auto f = sample.values(sample.column(c.field, sampleFile.string()));
      io::ProfileComparison r;
      try {
        r = io::compareProfile(x, f, references[k].points, c.scale, c.excludeEnds);
      } catch (const core::Error& e) {
        throw core::Error("comparison '" + c.name + "' (" + c.where.str() + ") of " + sampleFile.string() +
                          " with [" + c.section + "] of " + referenceFiles[k].string() + ": " + e.what());
      }
      io::Table out;
      out.comments = {"gcsphCompareLines time " + time.name + " comparison " + c.name,
                      "line " + c.line + " field " + c.field + " abscissa " + c.abscissa,
                      "reference " + referenceFiles[k].string() + " [" + c.section + "] scale " +
                          io::formatNumber(c.scale) + " excluded " + std::to_string(r.excluded),
                      "maxDeviation " + io::formatNumber(r.maxDeviation) + " meanDeviation " +
                          io::formatNumber(r.meanDeviation)};
      out.columns = {c.abscissa, "reference", "sampled", "deviation"};
      for (std::size_t m = 0; m < r.abscissa.size(); ++m)
        out.rows.push_back({r.abscissa[m], r.reference[m], r.sampled[m], r.deviation[m]});
      io::writeTable(outDir / (c.name + ".dat"), out);
      log.info("line " + c.line + " field " + c.field + " maxDeviation " + sci(r.maxDeviation) + " meanDeviation " +
               sci(r.meanDeviation));
      if (r.maxDeviation > worst || worstName.empty()) {
        worst = r.maxDeviation;
        worstName = c.name + " at time " + time.name + ", " + c.abscissa + " = " + io::formatNumber(r.worstAbscissa);
      }
    }
  }
  int rc = 0;
  if (tolerance >= 0 && worst > tolerance) {
    log.warning("maxDeviation " + sci(worst) + " (" + worstName + ") exceeds -tolerance " + sci(tolerance));
    rc = 1;
  }
  log.info("End");
  return rc;
}

}  // namespace

int main(int argc, char* argv[])
{
  return core::runMain(argc, argv, run);
}
