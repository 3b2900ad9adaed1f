#pragma once
// The particles of one time folder as one point set, for output (gcsphToVTK): every
// cloud of <time>/lagrangian/ (fluid first, then boundary, then any other in name order),
// with every field file found in any cloud. A field a cloud lacks (fluid clouds have no
// n, dS, bodyId) is filled for that cloud's points with 0, and with -1 for bodyId (the
// "no body" value of ParticleStore.hpp), so every field covers every point.
#include "core/FieldIO.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gcsph::io {

struct PointCloudData {
  std::vector<std::string> cloudNames;     // cloud index -> name
  std::vector<core::Vector> points;        // all clouds, in cloudNames order
  std::vector<std::int32_t> cloud;         // per point: its cloud's index
  std::map<std::string, std::vector<double>> scalars;
  std::map<std::string, std::vector<core::Vector>> vectors;
  std::map<std::string, std::vector<std::int32_t>> labels;

  std::size_t size() const { return points.size(); }
};

// Reads every cloud of `timeDir`. Throws a core::Error if the time folder has no
// lagrangian/ clouds, a cloud has no positions, a field's length differs from its cloud's
// positions (naming the file), or one field name has different classes in two clouds.
PointCloudData readPointClouds(const std::filesystem::path& timeDir);

}  // namespace gcsph::io
