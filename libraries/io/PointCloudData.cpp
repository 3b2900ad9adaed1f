#include "io/PointCloudData.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <set>

namespace gcsph::io {

namespace {

// fluid, boundary, then the rest by name: the order readers expect (cloud 0 is the fluid).
std::vector<std::string> orderedClouds(const std::filesystem::path& lagrangian)
{
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(lagrangian))
    if (e.is_directory() && e.path().filename().string().front() != '.') names.push_back(e.path().filename().string());
  const auto rank = [](const std::string& n) { return n == "fluid" ? 0 : (n == "boundary" ? 1 : 2); };
  std::sort(names.begin(), names.end(),
            [&](const std::string& a, const std::string& b) { return std::pair(rank(a), a) < std::pair(rank(b), b); });
  return names;
}

template <class T>
void append(std::vector<T>& all, std::size_t before, const std::vector<T>& values, T fill)
{
  all.resize(before, fill);
  all.insert(all.end(), values.begin(), values.end());
}

}  // namespace

PointCloudData readPointClouds(const std::filesystem::path& timeDir)
{
  const std::filesystem::path lagrangian = timeDir / "lagrangian";
  if (!std::filesystem::is_directory(lagrangian))
    throw core::Error("time folder " + timeDir.string() + " has no particles: " + lagrangian.string() +
                      " does not exist");
  PointCloudData d;
  d.cloudNames = orderedClouds(lagrangian);
  if (d.cloudNames.empty()) throw core::Error(lagrangian.string() + " holds no cloud folders");
  std::map<std::string, std::string> classOf;
  for (std::size_t c = 0; c < d.cloudNames.size(); ++c) {
    const std::filesystem::path dir = lagrangian / d.cloudNames[c];
    const std::filesystem::path positionsFile = dir / "positions";
    if (!std::filesystem::exists(positionsFile))
      throw core::Error("cloud " + dir.string() + " has no positions file");
    const std::size_t before = d.points.size();
    const auto positions = core::readVectorField(positionsFile);
    d.points.insert(d.points.end(), positions.begin(), positions.end());
    d.cloud.resize(d.points.size(), static_cast<std::int32_t>(c));
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename() != "positions" && e.path().filename().string().front() != '.')
        files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const std::string name = file.filename().string();
      const core::FieldHeader h = core::readFieldHeader(file);
      if (auto it = classOf.find(name); it != classOf.end() && it->second != h.className)
        throw core::Error("field '" + name + "' is a " + h.className + " in " + file.string() + " but a " + it->second +
                          " in another cloud");
      classOf[name] = h.className;
      std::size_t count = 0;
      if (h.className == "scalarField") {
        const auto v = core::readScalarField(file);
        count = v.size();
        append(d.scalars[name], before, v, 0.0);
      } else if (h.className == "vectorField") {
        const auto v = core::readVectorField(file);
        count = v.size();
        append(d.vectors[name], before, v, core::Vector{0, 0, 0});
      } else if (h.className == "labelField") {
        const auto v = core::readLabelField(file);
        count = v.size();
        append(d.labels[name], before, v, name == "bodyId" ? -1 : 0);
      } else {
        throw core::Error(file.string() + ": field class '" + h.className +
                          "' is not one of scalarField, vectorField, labelField");
      }
      if (count != positions.size())
        throw core::FatalIOError({file.string(), 0, 0}, "field has " + std::to_string(count) + " values but the cloud has " +
                                                            std::to_string(positions.size()) + " positions");
    }
  }
  // Fields missing from the last clouds: pad to every point.
  const std::size_t n = d.points.size();
  for (auto& [name, v] : d.scalars) v.resize(n, 0.0);
  for (auto& [name, v] : d.vectors) v.resize(n, core::Vector{0, 0, 0});
  for (auto& [name, v] : d.labels) v.resize(n, name == "bodyId" ? -1 : 0);
  return d;
}

}  // namespace gcsph::io
