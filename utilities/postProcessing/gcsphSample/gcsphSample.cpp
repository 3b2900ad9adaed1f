// gcsphSample: fields of the particles along the lines and at the points of
// system/sampleDict (io/SampleSet.hpp), for each selected time (default: the latest), by
// second-order (quadratic least-squares) SPH interpolation from all particles, fluid and
// boundary (SampleInterpolator, sph/QuadraticInterpolation.hpp).
// Writes postProcessing/sample/<time>/<set>.xy (io/Table.hpp):
//   # gcsphSample time 0.5 line uVertical
//   # distance x y z Ux Uy Uz p
// a vector field f giving the columns fx fy fz, a scalar f the column f.
// A point with no particle within the support radius is an error naming the set and the
// point; with -noSupportAsNaN its values are written as nan and a warning is logged.
// A `particles` set writes the particles in its box as they are (x y z kind and the
// fields, no fit), e.g. a slab for a snapshot (tutorials/multiParticle/snapshots).
#include "SampleInterpolator.hpp"

#include "core/Banner.hpp"
#include "core/CaseDirectory.hpp"
#include "core/CommandLine.hpp"
#include "core/Dictionary.hpp"
#include "core/FieldIO.hpp"
#include "core/Log.hpp"
#include "geometry/BoxDomainReader.hpp"
#include "io/SampleSet.hpp"
#include "io/Table.hpp"
#include "parallel/Backend.hpp"
#include "particles/CloudIO.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

using namespace gcsph;

namespace {

const char* const clouds[] = {"fluid", "boundary"};

// One field over all particles (fluid then boundary), as components.
struct FieldComponents {
  std::vector<std::string> names;             // "Ux" "Uy" "Uz" or "p"
  std::vector<std::vector<double>> values;    // per component, per particle
};

FieldComponents readField(const std::filesystem::path& timeDir, const std::string& field)
{
  FieldComponents fc;
  std::string className;
  for (const char* cloud : clouds) {
    const auto file = particles::cloudPath(timeDir, cloud) / field;
    if (!std::filesystem::exists(file))
      throw core::Error("cannot sample field '" + field + "': " + file.string() +
                        " does not exist (sampled fields must be in both the fluid and the boundary cloud)");
    const core::FieldHeader h = core::readFieldHeader(file);
    if (className.empty()) className = h.className;
    if (h.className == "vectorField") {
      const auto v = core::readVectorField(file);
      if (fc.values.empty()) {
        fc.names = {field + "x", field + "y", field + "z"};
        fc.values.resize(3);
      }
      for (int a = 0; a < 3; ++a)
        for (const auto& x : v) fc.values[a].push_back(x[a]);
    } else if (h.className == "scalarField") {
      const auto v = core::readScalarField(file);
      if (fc.values.empty()) {
        fc.names = {field};
        fc.values.resize(1);
      }
      fc.values[0].insert(fc.values[0].end(), v.begin(), v.end());
    } else {
      throw core::Error("cannot sample field '" + field + "' of " + file.string() + ": it is a " + h.className +
                        " (only scalarField and vectorField can be interpolated)");
    }
    if (h.className != className)
      throw core::Error("field '" + field + "' is a " + className + " in one cloud and a " + h.className +
                        " in " + file.string());
  }
  return fc;
}

std::string pointText(const core::Vector& x)
{
  std::ostringstream os;
  os << '(' << x[0] << ' ' << x[1] << ' ' << x[2] << ')';
  return os.str();
}

// The rows of a particle set: x y z kind of the particles in its box, then its fields.
io::Table particleTable(const io::SampleSet& set, const std::vector<std::array<double, 3>>& positions,
                        const std::vector<double>& kinds, const std::filesystem::path& timeDir,
                        std::map<std::string, FieldComponents>& cache)
{
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    bool in = true;
    for (int a = 0; a < 3; ++a) in = in && positions[i][a] >= set.min[a] && positions[i][a] <= set.max[a];
    if (in) inside.push_back(i);
  }
  io::Table t;
  t.columns = {"x", "y", "z", "kind"};
  for (std::size_t i : inside) t.rows.push_back({positions[i][0], positions[i][1], positions[i][2], kinds[i]});
  for (const auto& field : set.fields) {
    auto it = cache.find(field);
    if (it == cache.end()) it = cache.emplace(field, readField(timeDir, field)).first;
    const FieldComponents& fc = it->second;
    for (std::size_t c = 0; c < fc.names.size(); ++c) {
      if (fc.values[c].size() != positions.size())
        throw core::Error("field '" + field + "' of " + timeDir.string() + " has " +
                          std::to_string(fc.values[c].size()) + " values for " + std::to_string(positions.size()) +
                          " particles");
      t.columns.push_back(fc.names[c]);
      for (std::size_t k = 0; k < inside.size(); ++k) t.rows[k].push_back(fc.values[c][inside[k]]);
    }
  }
  return t;
}

int sampleTime(const core::CaseDirectory& caseDir, const core::CaseDirectory::Time& time,
               const std::vector<io::SampleSet>& sets, const sph::PeriodicBox<double>& box, double R,
               const parallel::Exec& exec, bool noSupportAsNaN, core::Log& log)
{
  const std::filesystem::path timeDir = caseDir.timePath(time.name);
  std::vector<std::array<double, 3>> positions;
  std::vector<double> volumes, kinds;
  for (const char* cloud : clouds) {
    const auto store = particles::readCloud<double>(
        timeDir, cloud, std::string(cloud) == "fluid" ? particles::CloudLayout::fluid : particles::CloudLayout::boundary);
    const auto v = store.view();
    for (Index i = 0; i < v.n; ++i) {
      positions.push_back({v.position[i].x, v.position[i].y, v.position[i].z});
      volumes.push_back(v.mass[i] / v.rho[i]);
      kinds.push_back(static_cast<double>(v.kind[i]));
    }
  }
  // The fit only where a line or point set needs it (its neighbour search and B tensors).
  std::unique_ptr<sample::SampleInterpolator> fit;
  for (const auto& set : sets)
    if (set.type != io::SampleSet::Type::particles && !fit) {
      fit = std::make_unique<sample::SampleInterpolator>(exec, box, R, positions, volumes);
      std::ostringstream os;
      os << "Time " << time.name << ": " << positions.size() << " particles, B fallbacks " << fit->fallbacks();
      log.info(os.str());
      if (fit->fallbacks() > 0)
        log.warning(std::to_string(fit->fallbacks()) +
                    " particles have a fallback B (too few or coplanar neighbours): samples near them are not exact "
                    "for linear fields");
    }
  if (!fit) log.info("Time " + time.name + ": " + std::to_string(positions.size()) + " particles");

  std::map<std::string, FieldComponents> cache;
  const std::filesystem::path outDir = caseDir.root() / "postProcessing" / "sample" / time.name;
  for (const auto& set : sets) {
    const auto file = outDir / (set.name + ".xy");
    if (set.type == io::SampleSet::Type::particles) {
      io::Table t = particleTable(set, positions, kinds, timeDir, cache);
      t.comments.push_back("gcsphSample time " + time.name + " particles " + set.name +
                           " (kind: 0 fluid, 1 wall, 2 symmetry, 3 solidSurface)");
      if (t.rows.empty()) log.warning("sample set '" + set.name + "' (" + set.where.str() + "): no particle in the box");
      io::writeTable(file, t);
      log.info("    " + set.name + ": " + std::to_string(t.rows.size()) + " particles -> " + file.string());
      continue;
    }
    const sample::SampleInterpolator& interpolator = *fit;
    io::Table t;
    t.comments.push_back("gcsphSample time " + time.name + " " +
                         (set.type == io::SampleSet::Type::line ? "line " : "points ") + set.name);
    t.columns = {"distance", "x", "y", "z"};
    t.rows.resize(set.points.size());
    for (std::size_t k = 0; k < set.points.size(); ++k)
      t.rows[k] = {set.distance[k], set.points[k][0], set.points[k][1], set.points[k][2]};
    for (const auto& field : set.fields) {
      auto it = cache.find(field);
      if (it == cache.end()) it = cache.emplace(field, readField(timeDir, field)).first;
      const FieldComponents& fc = it->second;
      for (std::size_t c = 0; c < fc.names.size(); ++c) {
        const std::vector<double> v = interpolator.interpolate(fc.values[c], set.points);
        if (interpolator.firstOrderPoints() > 0 && c == 0)
          log.warning("sample set '" + set.name + "', field " + field + ": " +
                      std::to_string(interpolator.firstOrderPoints()) +
                      " points have too few or degenerate neighbours for the quadratic fit and got the first-order "
                      "interpolation (exact for linear fields only)");
        t.columns.push_back(fc.names[c]);
        std::vector<std::size_t> unsupported;
        for (std::size_t k = 0; k < v.size(); ++k) {
          if (std::isnan(v[k])) unsupported.push_back(k);
          t.rows[k].push_back(v[k]);
        }
        if (!unsupported.empty() && c == 0 && &field == &set.fields.front()) {
          std::string list;
          for (std::size_t m = 0; m < unsupported.size() && m < 10; ++m)
            list += "\n    point " + std::to_string(unsupported[m]) + " " + pointText(set.points[unsupported[m]]);
          if (unsupported.size() > 10) list += "\n    ... and " + std::to_string(unsupported.size() - 10) + " more";
          const std::string what = "sample set '" + set.name + "' (" + set.where.str() + "): " +
                                   std::to_string(unsupported.size()) +
                                   " points have no particle within the support radius " + io::formatNumber(R) +
                                   ":" + list;
          if (!noSupportAsNaN)
            throw core::Error(what + "\n  move them into the fluid, or give -noSupportAsNaN to write them as nan");
          log.warning(what + "\n  written as nan (-noSupportAsNaN)");
        }
      }
    }
    io::writeTable(file, t);
    log.info("    " + set.name + ": " + std::to_string(set.points.size()) + " points -> " + file.string());
  }
  return 0;
}

int run(int argc, char* argv[])
{
  core::CommonOptions common;
  common.times = true;
  common.backend = true;
  common.threads = true;
  core::CommandLine cl("gcsphSample",
                       "Samples particle fields along the lines and at the points of system/sampleDict by a "
                       "second-order SPH fit (exact for quadratic fields), and lists the particles in its "
                       "particle sets' boxes; writes postProcessing/sample/<time>/<set>.xy (default: the latest time).",
                       common);
  core::po::options_description own("gcsphSample options");
  own.add_options()("dict", core::po::value<std::string>()->default_value("system/sampleDict"),
                    "the sample dictionary, relative to the case")(
      "noSupportAsNaN", "write points without supporting particles as nan (with a warning) instead of failing");
  cl.addOptions(own);
  if (auto rc = cl.parseOrExit(argc, argv)) return *rc;

  const core::CaseDirectory caseDir(cl.casePath());
  parallel::Exec exec;
  exec.backend = parallel::parseBackend(cl.backend().value_or("auto"));
  std::vector<core::CaseDirectory::Time> times;
  if (cl.timeRanges())
    times = caseDir.selectTimes(*cl.timeRanges());
  else
    times = {caseDir.latestTime()};

  if (cl.showBanner())
    std::cout << core::Banner::collect("gcsphSample", caseDir.root(),
                                       std::string(parallel::backendName(exec.backend)) + ": " +
                                           parallel::describeDevice(exec.backend))
                     .str();
  core::Log log(std::cout);
  const auto sampleDict = core::Dictionary::read(caseDir.root() / cl.get<std::string>("dict"));
  const auto sets = io::readSampleSets(sampleDict);
  const auto particleDict = core::Dictionary::read(caseDir.systemPath("particleDict"));
  const auto bcDict = core::Dictionary::read(caseDir.constantPath("boundaryConditions"));
  const auto schemes = core::Dictionary::read(caseDir.systemPath("sphSchemes"));
  const double delta0 = particleDict.get<double>("delta0");
  const double support = schemes.getOrDefault<double>("support", 3.0);
  schemes.getEnumOrDefault("kernel", {"quintic"}, "quintic");
  const geometry::BoxDomain domain = geometry::readBoxDomain(particleDict, bcDict);
  sph::PeriodicBox<double> box;
  box.lower = domain.min;
  box.length = domain.length();
  for (int a = 0; a < 3; ++a) box.periodic[a] = domain.periodic(a);
  const double R = support * delta0;
  log.settings("Settings of system/sphSchemes", schemes.settingsUsed());
  log.info("Sampling " + std::to_string(sets.size()) + " sets at " + std::to_string(times.size()) +
           " times, support radius " + io::formatNumber(R));
  for (const auto& t : times) sampleTime(caseDir, t, sets, box, R, exec, cl.given("noSupportAsNaN"), log);
  log.info("End");
  return 0;
}

}  // namespace

int main(int argc, char* argv[])
{
  return core::runMain(argc, argv, run);
}
