#include "particles/CloudIO.hpp"

#include "core/Error.hpp"
#include "particles/ParticleSelection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>

namespace gcsph::particles {

namespace fs = std::filesystem;

std::vector<std::string> cloudFieldNames(CloudLayout layout)
{
  std::vector<std::string> names{"positions", "U", "p", "rho", "mass", "kind"};
  if (layout == CloudLayout::boundary) names.insert(names.end(), {"n", "dS", "bodyId"});
  return names;
}

std::vector<std::string> bodyFrameFieldNames()
{
  return {"bodyPosition", "bodyNormal"};
}

fs::path cloudPath(const fs::path& timeDir, std::string_view cloud)
{
  return timeDir / "lagrangian" / std::string(cloud);
}

namespace {

std::string layoutName(CloudLayout layout)
{
  return layout == CloudLayout::boundary ? "boundary" : "fluid";
}

template <class Real>
std::vector<core::Vector> widen(std::span<const Vec3<Real>> v)
{
  std::vector<core::Vector> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = {double(v[i].x), double(v[i].y), double(v[i].z)};
  return out;
}

template <class Real>
std::vector<double> widen(std::span<const Real> v)
{
  return std::vector<double>(v.begin(), v.end());
}

// A double from a file as Real; a float store cannot hold what overflows float.
template <class Real>
Real narrow(double v, const fs::path& file, std::size_t i)
{
  if constexpr (!std::is_same_v<Real, double>) {
    if (std::abs(v) > double(std::numeric_limits<Real>::max()))
      throw core::FatalIOError(core::SourceLocation{file.string()},
                               "entry " + std::to_string(i) + " = " + std::to_string(v) +
                                   " overflows single precision; run this case in double precision");
  }
  return static_cast<Real>(v);
}

// Each field of a cloud must have one entry per particle.
void checkLength(const fs::path& file, std::size_t size, std::size_t expected, const fs::path& positionsFile)
{
  if (size != expected)
    throw core::FatalIOError(core::SourceLocation{file.string()},
                             std::to_string(size) + " entries, but " + positionsFile.string() + " has " +
                                 std::to_string(expected) + " particles: every field of a cloud needs one entry per "
                                                            "particle");
}

// The body-frame files of a boundary cloud: both or neither; required by a solidSurface
// particle (its world position and normal are rebuilt from them by the solver).
template <class Real, class ReadVectors>
void readBodyFrame(const fs::path& dir, ParticleStore<Real>& host, ReadVectors readVectors)
{
  const bool position = fs::is_regular_file(dir / "bodyPosition");
  const bool normal = fs::is_regular_file(dir / "bodyNormal");
  if (position != normal)
    throw core::Error("missing field file " + (dir / (position ? "bodyNormal" : "bodyPosition")).string() +
                      ": a boundary cloud's body-frame fields bodyPosition and bodyNormal come together");
  if (position) {
    host.setBodyFrame(true);
    const auto v = host.view();
    readVectors("bodyPosition", v.bodyPosition);
    readVectors("bodyNormal", v.bodyNormal);
    return;
  }
  const auto v = host.cview();
  for (Index i = 0; i < v.n; ++i)
    if (v.kind[i] == ParticleKind::solidSurface)
      throw core::FatalIOError(core::SourceLocation{(dir / "kind").string()},
                               "particle " + std::to_string(i) +
                                   " is a solidSurface particle, but the cloud has no bodyPosition and bodyNormal "
                                   "files (gcsphMeshSolids writes them)");
}

}  // namespace

template <class Real>
void writeCloud(const fs::path& timeDir, std::string_view cloud, const ParticleStore<Real>& store, CloudLayout layout,
                core::WriteFormat format, std::string_view timeName)
{
  // Output is host work: a device store is copied once, then written field by field.
  const ParticleStore<Real> hostCopy =
      store.space() == parallel::Backend::cpu ? ParticleStore<Real>(parallel::Backend::cpu)
                                              : ParticleStore<Real>(store, parallel::Backend::cpu);
  const ParticleStore<Real>& host = store.space() == parallel::Backend::cpu ? store : hostCopy;
  const auto v = host.view();
  const auto n = static_cast<std::size_t>(v.n);
  const auto span = [n](const auto& s) { return std::span(s.data(), n); };

  const fs::path dir = cloudPath(timeDir, cloud);
  fs::create_directories(dir);
  const std::string location =
      (timeName.empty() ? timeDir.filename().string() : std::string(timeName)) + "/lagrangian/" + std::string(cloud);

  core::writeVectorField(dir / "positions", widen<Real>(span(v.position)), format, location);
  core::writeVectorField(dir / "U", widen<Real>(span(v.velocity)), format, location);
  core::writeScalarField(dir / "p", widen<Real>(span(v.p)), format, location);
  core::writeScalarField(dir / "rho", widen<Real>(span(v.rho)), format, location);
  core::writeScalarField(dir / "mass", widen<Real>(span(v.mass)), format, location);
  std::vector<std::int32_t> kind(n);
  for (std::size_t i = 0; i < n; ++i) kind[i] = static_cast<std::int32_t>(v.kind[Index(i)]);
  core::writeLabelField(dir / "kind", kind, format, location);
  if (layout == CloudLayout::boundary) {
    core::writeVectorField(dir / "n", widen<Real>(span(v.normal)), format, location);
    core::writeScalarField(dir / "dS", widen<Real>(span(v.area)), format, location);
    core::writeLabelField(dir / "bodyId", span(v.bodyId), format, location);
    const bool hasSolids =
        std::any_of(v.kind.data(), v.kind.data() + n, [](ParticleKind k) { return k == ParticleKind::solidSurface; });
    if (hasSolids) {
      if (!host.hasBodyFrame())
        throw core::Error("cannot write cloud '" + std::string(cloud) + "' to " + dir.string() +
                          ": it has solidSurface particles but no body-frame fields (bodyPosition, bodyNormal)");
      core::writeVectorField(dir / "bodyPosition", widen<Real>(span(v.bodyPosition)), format, location);
      core::writeVectorField(dir / "bodyNormal", widen<Real>(span(v.bodyNormal)), format, location);
    }
  }
}

template <class Real>
ParticleStore<Real> readCloud(const fs::path& timeDir, std::string_view cloud, CloudLayout layout,
                              parallel::Backend space)
{
  const fs::path dir = cloudPath(timeDir, cloud);
  for (const auto& name : cloudFieldNames(layout)) {
    if (!fs::is_regular_file(dir / name)) {
      std::string all;
      for (const auto& f : cloudFieldNames(layout)) all += (all.empty() ? "" : ", ") + f;
      throw core::Error("missing field file " + (dir / name).string() + " of the " + layoutName(layout) + " cloud '" +
                        std::string(cloud) + "' (a " + layoutName(layout) + " cloud has the fields " + all + ")");
    }
  }

  const fs::path positionsFile = dir / "positions";
  const auto positions = core::readVectorField(positionsFile);
  if (positions.size() > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw core::FatalIOError(core::SourceLocation{positionsFile.string()},
                             std::to_string(positions.size()) + " particles: more than a particle store can index (" +
                                 std::to_string(std::numeric_limits<Index>::max()) + ")");
  const std::size_t n = positions.size();

  ParticleStore<Real> host(parallel::Backend::cpu, static_cast<Index>(n));
  const auto v = host.view();

  const auto readVectors = [&](const char* name, parallel::Span<Vec3<Real>> dst) {
    const fs::path file = dir / name;
    const auto values = file == positionsFile ? positions : core::readVectorField(file);
    checkLength(file, values.size(), n, positionsFile);
    for (std::size_t i = 0; i < n; ++i)
      dst[Index(i)] = Vec3<Real>{narrow<Real>(values[i][0], file, i), narrow<Real>(values[i][1], file, i),
                                 narrow<Real>(values[i][2], file, i)};
  };
  const auto readScalars = [&](const char* name, parallel::Span<Real> dst) {
    const fs::path file = dir / name;
    const auto values = core::readScalarField(file);
    checkLength(file, values.size(), n, positionsFile);
    for (std::size_t i = 0; i < n; ++i) dst[Index(i)] = narrow<Real>(values[i], file, i);
  };

  readVectors("positions", v.position);
  readVectors("U", v.velocity);
  readScalars("p", v.p);
  readScalars("rho", v.rho);
  readScalars("mass", v.mass);
  {
    const fs::path file = dir / "kind";
    const auto kind = core::readLabelField(file);
    checkLength(file, kind.size(), n, positionsFile);
    for (std::size_t i = 0; i < n; ++i) {
      if (kind[i] < 0 || kind[i] > lastParticleKind)
        throw core::FatalIOError(core::SourceLocation{file.string()},
                                 "entry " + std::to_string(i) + " = " + std::to_string(kind[i]) +
                                     " is not a particle kind (0 fluid, 1 wall, 2 symmetry, 3 solidSurface)");
      v.kind[Index(i)] = static_cast<ParticleKind>(kind[i]);
    }
  }
  if (layout == CloudLayout::boundary) {
    readVectors("n", v.normal);
    readScalars("dS", v.area);
    const fs::path file = dir / "bodyId";
    const auto bodyId = core::readLabelField(file);
    checkLength(file, bodyId.size(), n, positionsFile);
    for (std::size_t i = 0; i < n; ++i) {
      if (bodyId[i] < -1)
        throw core::FatalIOError(core::SourceLocation{file.string()},
                                 "entry " + std::to_string(i) + " = " + std::to_string(bodyId[i]) +
                                     " is not a body index (-1 for none, else 0, 1, ...)");
      v.bodyId[Index(i)] = bodyId[i];
    }
    readBodyFrame(dir, host, [&](const char* name, parallel::Span<Vec3<Real>> dst) { readVectors(name, dst); });
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      v.normal[Index(i)] = Vec3<Real>{};
      v.area[Index(i)] = Real(0);
      v.bodyId[Index(i)] = -1;
    }
  }
  if (space == parallel::Backend::cpu) return host;
  return ParticleStore<Real>(host, space);
}

template <class Real>
ParticleStore<Real> readFluidAndBoundary(const fs::path& timeDir)
{
  const auto fluid = readCloud<Real>(timeDir, "fluid", CloudLayout::fluid);
  const auto boundary = readCloud<Real>(timeDir, "boundary", CloudLayout::boundary);
  ParticleStore<Real> all = concatenate<Real>({&fluid, &boundary});  // body frame if the boundary has one
  const auto a = all.cview();
  for (Index i = 0; i < fluid.size(); ++i)
    if (a.kind[i] != ParticleKind::fluid)
      throw core::Error(cloudPath(timeDir, "fluid").string() + ": particle " + std::to_string(i) +
                        " is not of kind fluid (0)");
  for (Index i = fluid.size(); i < all.size(); ++i)
    if (a.kind[i] == ParticleKind::fluid)
      throw core::Error(cloudPath(timeDir, "boundary").string() + ": particle " + std::to_string(i - fluid.size()) +
                        " is of kind fluid (0)");
  return all;
}

template void writeCloud<float>(const fs::path&, std::string_view, const ParticleStore<float>&, CloudLayout,
                                core::WriteFormat, std::string_view);
template void writeCloud<double>(const fs::path&, std::string_view, const ParticleStore<double>&, CloudLayout,
                                 core::WriteFormat, std::string_view);
template ParticleStore<float> readCloud<float>(const fs::path&, std::string_view, CloudLayout, parallel::Backend);
template ParticleStore<double> readCloud<double>(const fs::path&, std::string_view, CloudLayout, parallel::Backend);
template ParticleStore<float> readFluidAndBoundary<float>(const fs::path&);
template ParticleStore<double> readFluidAndBoundary<double>(const fs::path&);

}  // namespace gcsph::particles
