#pragma once
// A body's shape from its `shape { type ...; }` sub-dictionary of constant/solidsDict
// (the types and their keys: SolidsDict.hpp), built by the geometry library's builders.
#include "core/Dictionary.hpp"
#include "geometry/Shape.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace gcsph::solids {

struct ShapeDefinition {
  std::string type;                              // "sphere", "cuboid", ...
  std::shared_ptr<const geometry::Shape> shape;  // in shape coordinates
};

// Builds the shape of body `body`; relative mesh files are taken from caseRoot. Throws
// core::FatalIOError naming the file, line, key and body on a bad entry (unknown or
// missing key, wrong type, a non-positive dimension, a mesh that does not load, a mesh in
// a build without assimp).
ShapeDefinition readShape(const core::Dictionary& shapeDict, const std::string& body,
                          const std::filesystem::path& caseRoot);

}  // namespace gcsph::solids
