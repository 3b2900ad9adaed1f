#pragma once
// Reads the solid of an STL (ASCII or binary) or OBJ file through assimp into a checked
// TriangleMesh (NUMERICS.md 2.6; DESIGN.md: `constant/triSurface/*.stl`). Built only with
// GCSPH_WITH_ASSIMP (GCSPH_HAVE_ASSIMP is then defined for the users of geometry).
//
// The import asks assimp for no post-processing but aiProcess_JoinIdenticalVertices, which
// joins vertices of identical coordinates and changes nothing else: nothing is
// triangulated, repaired, re-oriented or dropped behind the user's back. TriangleMesh then
// welds near-identical vertices and checks the surface (closed, consistently and outward
// oriented, no degenerate or non-finite triangle). Polygons of an OBJ file are split here,
// explicitly, into fans of triangles when they are planar and convex, and notes() says how
// many were; other polygons, lines and points are errors. Triangles are numbered in file
// order (after that split), over all the meshes of the file; an OBJ file's objects and
// groups become one solid.
//
// assimp stores coordinates as float: about 7 significant digits survive the import.
//
// Errors (core::Error, each naming the file): scale <= 0 or not finite, a missing or
// unreadable file, an empty file, a binary STL shorter or longer than its header's
// triangle count says (naming the triangle where the data stop), a file assimp cannot
// parse (with assimp's reason), no meshes or no triangles, and every check of TriangleMesh.
#include "geometry/TriangleMesh.hpp"

#include <filesystem>

namespace gcsph::geometry {

// `scale` multiplies the file's coordinates into metres (0.001 for a file in millimetres).
TriangleMesh readTriangleMesh(const std::filesystem::path& path, double scale = 1.0, TriangleMeshOptions options = {});

}  // namespace gcsph::geometry
