#pragma once
// The sample sets of system/sampleDict (gcsphSample):
//   lines
//   {
//       uVertical { start (0.5 0 0.05); end (0.5 1 0.05); nPoints 101; fields (U p); }
//   }
//   points
//   {
//       probes { points ((0.5 0.5 0.05) (0.25 0.75 0.05)); fields (p); }
//   }
//   particles
//   {
//       midPlane { min (0 0 0.0499); max (1 1 0.0501); fields (U p); }
//   }
// A line has nPoints >= 2 points evenly spaced from start to end (both included); its
// distance column is the distance from start. A point set keeps the given order; its
// distance is the length along the polyline through the points (0 at the first).
// A particle set is no interpolation: the particles themselves (fluid, then boundary) whose
// positions lie in the box [min, max] (faces included), with their own field values, e.g.
// the particles of a slab for a snapshot; its table has the columns x y z kind (the
// ParticleKind code: 0 fluid, 1 wall, 2 symmetry, 3 solidSurface) and no distance.
// Set names are one namespace over lines, points and particles (each writes <name>.xy).
#include "core/Dictionary.hpp"
#include "core/FieldIO.hpp"

#include <string>
#include <vector>

namespace gcsph::io {

struct SampleSet {
  enum class Type { line, points, particles };

  std::string name;
  Type type = Type::line;
  std::vector<core::Vector> points;  // line, points
  std::vector<double> distance;     // one per point
  core::Vector min{}, max{};        // particles: the box
  std::vector<std::string> fields;  // field names of the time folder's clouds, e.g. U p
  core::SourceLocation where;       // of the set's keyword, for messages
};

// Reads every set of a sampleDict. Throws a core::FatalIOError naming the file, line and
// keyword for: no `lines`, `points` or `particles` at all, unknown keywords (with a "did you
// mean"), nPoints < 2, start == end, an empty point or field list, a repeated field, a set
// name used twice, a non-finite coordinate, a box with min > max in a direction.
std::vector<SampleSet> readSampleSets(const core::Dictionary& sampleDict);

}  // namespace gcsph::io
