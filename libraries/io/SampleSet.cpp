#include "io/SampleSet.hpp"

#include <cmath>
#include <set>

namespace gcsph::io {

namespace {

double distanceBetween(const core::Vector& a, const core::Vector& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

core::SourceLocation entryWhere(const core::Dictionary& d, const std::string& key)
{
  const core::DictionaryEntry* e = d.findEntry(key);
  return e ? e->where : d.where();
}

void checkFinite(const core::Dictionary& d, const std::string& key, const core::Vector& v)
{
  for (double c : v)
    if (!std::isfinite(c)) throw core::FatalIOError(entryWhere(d, key), "coordinates must be finite", d.scope() + "/" + key);
}

std::vector<std::string> readFields(const core::Dictionary& d)
{
  auto fields = d.get<std::vector<std::string>>("fields");
  if (fields.empty())
    throw core::FatalIOError(entryWhere(d, "fields"), "the field list is empty: name the fields to sample, e.g. (U p)",
                             d.scope() + "/fields");
  std::set<std::string> seen;
  for (const auto& f : fields)
    if (!seen.insert(f).second)
      throw core::FatalIOError(entryWhere(d, "fields"), "field '" + f + "' is listed twice", d.scope() + "/fields");
  return fields;
}

SampleSet readLine(const core::Dictionary& d, const std::string& name)
{
  d.checkKeys({"start", "end", "nPoints", "fields"});
  SampleSet s;
  s.name = name;
  s.type = SampleSet::Type::line;
  s.where = d.where();
  const auto start = d.get<core::Vector>("start");
  const auto end = d.get<core::Vector>("end");
  checkFinite(d, "start", start);
  checkFinite(d, "end", end);
  const int n = d.get<int>("nPoints");
  if (n < 2)
    throw core::FatalIOError(entryWhere(d, "nPoints"), "a line needs nPoints >= 2, found " + std::to_string(n),
                             d.scope() + "/nPoints");
  const double length = distanceBetween(start, end);
  if (!(length > 0))
    throw core::FatalIOError(entryWhere(d, "end"), "start and end are the same point: a line needs a length",
                             d.scope() + "/end");
  s.fields = readFields(d);
  for (int k = 0; k < n; ++k) {
    // The last point is `end` exactly (not start + 1.0 * (end - start) with round-off).
    const double t = static_cast<double>(k) / (n - 1);
    core::Vector x;
    for (int a = 0; a < 3; ++a) x[a] = k == n - 1 ? end[a] : start[a] + t * (end[a] - start[a]);
    s.points.push_back(x);
    s.distance.push_back(k == n - 1 ? length : t * length);
  }
  return s;
}

SampleSet readPoints(const core::Dictionary& d, const std::string& name)
{
  d.checkKeys({"points", "fields"});
  SampleSet s;
  s.name = name;
  s.type = SampleSet::Type::points;
  s.where = d.where();
  s.points = d.get<std::vector<core::Vector>>("points");
  if (s.points.empty())
    throw core::FatalIOError(entryWhere(d, "points"), "the point list is empty", d.scope() + "/points");
  for (const auto& p : s.points) checkFinite(d, "points", p);
  s.fields = readFields(d);
  double along = 0;
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    if (k > 0) along += distanceBetween(s.points[k - 1], s.points[k]);
    s.distance.push_back(along);
  }
  return s;
}

SampleSet readParticles(const core::Dictionary& d, const std::string& name)
{
  d.checkKeys({"min", "max", "fields"});
  SampleSet s;
  s.name = name;
  s.type = SampleSet::Type::particles;
  s.where = d.where();
  s.min = d.get<core::Vector>("min");
  s.max = d.get<core::Vector>("max");
  checkFinite(d, "min", s.min);
  checkFinite(d, "max", s.max);
  for (int a = 0; a < 3; ++a)
    if (s.min[a] > s.max[a])
      throw core::FatalIOError(entryWhere(d, "max"),
                               std::string("the box is empty: max < min in ") + "xyz"[a] + " (" +
                                   std::to_string(s.max[a]) + " < " + std::to_string(s.min[a]) + ")",
                               d.scope() + "/max");
  s.fields = readFields(d);
  return s;
}

}  // namespace

std::vector<SampleSet> readSampleSets(const core::Dictionary& sampleDict)
{
  const char* const groups[] = {"lines", "points", "particles"};
  sampleDict.checkKeys({groups[0], groups[1], groups[2]});
  if (!sampleDict.found("lines") && !sampleDict.found("points") && !sampleDict.found("particles"))
    throw core::FatalIOError(sampleDict.where(),
                             "no sample sets: give a 'lines { ... }', 'points { ... }' or 'particles { ... }' dictionary");
  std::vector<SampleSet> sets;
  for (const char* group : groups) {
    if (!sampleDict.found(group)) continue;
    const core::Dictionary& g = sampleDict.subDict(group);
    for (const auto& name : g.keys()) {
      const core::DictionaryEntry* e = g.findEntry(name);
      if (!g.isDict(name))
        throw core::FatalIOError(e->where, std::string("each entry of '") + group + "' is a dictionary '" + name +
                                               " { ... }', found " + e->describe(),
                                 std::string(group) + "/" + name);
      for (const auto& other : sets)
        if (other.name == name)
          throw core::FatalIOError(e->where, "sample set name '" + name + "' is used twice (first at " +
                                                 other.where.str() + "); each set writes <name>.xy",
                                   std::string(group) + "/" + name);
      const core::Dictionary& d = g.subDict(name);
      const std::string kind = group;
      sets.push_back(kind == "lines" ? readLine(d, name) : kind == "points" ? readPoints(d, name) : readParticles(d, name));
    }
  }
  if (sets.empty())
    throw core::FatalIOError(sampleDict.where(), "no sample sets: 'lines', 'points' and 'particles' are empty");
  return sets;
}

}  // namespace gcsph::io
