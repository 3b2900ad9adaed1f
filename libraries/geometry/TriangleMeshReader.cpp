#include "geometry/TriangleMeshReader.hpp"

#include "core/Error.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace gcsph::geometry {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what)
{
  throw core::Error("triangle mesh '" + path.string() + "': " + what);
}

std::string lowerExtension(const std::filesystem::path& path)
{
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// assimp's own test (STLLoader.cpp, IsAsciiSTL): "solid" after leading blanks, and no byte
// above 127 in the first 500. Anything else is read as binary.
bool looksLikeAsciiStl(const std::string& head)
{
  const std::size_t start = head.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || head.compare(start, 5, "solid") != 0) return false;
  return std::none_of(head.begin(), head.end(), [](char c) { return static_cast<unsigned char>(c) > 127; });
}

// A binary STL is an 80-byte header, a uint32 triangle count and 50 bytes per triangle.
// assimp only says "failed to determine STL storage representation" when the size is off;
// say what is wrong, and where the data stop.
void checkBinaryStlSize(const std::filesystem::path& path, std::uintmax_t size, const std::string& head)
{
  if (size < 84)
    fail(path, "is " + std::to_string(size) +
                   " bytes long: too short for a binary STL (an 84-byte header), and not an ASCII STL (which starts "
                   "with 'solid')");
  std::uint32_t count = 0;
  std::memcpy(&count, head.data() + 80, 4);
  const std::uintmax_t expected = 84 + 50 * static_cast<std::uintmax_t>(count);
  if (size < expected)
    fail(path, "is a truncated binary STL: its header announces " + std::to_string(count) + " triangles (" +
                   std::to_string(expected) + " bytes) but the file has " + std::to_string(size) +
                   " bytes; the data stop in triangle " + std::to_string((size - 84) / 50) +
                   " (0-based); export or copy the file again");
  if (size > expected)
    fail(path, "is not a valid binary STL: its header announces " + std::to_string(count) + " triangles (" +
                   std::to_string(expected) + " bytes) but the file has " + std::to_string(size) +
                   " bytes; the count or the file is damaged");
}

struct Collected {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
  int splitPolygons = 0;
};

// Polygon `face` of `mesh`, at vertex offset `base`, as a fan of triangles if it is planar
// and convex; an error otherwise.
void addPolygon(const std::filesystem::path& path, const aiMesh& mesh, unsigned f, int base, Collected& out)
{
  const aiFace& face = mesh.mFaces[f];
  std::vector<Eigen::Vector3d> p;
  for (unsigned k = 0; k < face.mNumIndices; ++k) p.push_back(out.vertices[base + face.mIndices[k]]);
  Eigen::Vector3d newell = Eigen::Vector3d::Zero();
  double size = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector3d& a = p[k];
    const Eigen::Vector3d& b = p[(k + 1) % p.size()];
    newell += a.cross(b);
    size = std::max(size, (b - a).norm());
  }
  const Eigen::Vector3d n = newell.normalized();
  bool ok = newell.norm() > 0.0 && n.allFinite();
  for (std::size_t k = 0; ok && k < p.size(); ++k) {
    ok = std::abs(n.dot(p[k] - p[0])) <= 1e-6 * size &&
         (p[(k + 1) % p.size()] - p[k]).cross(p[(k + 2) % p.size()] - p[(k + 1) % p.size()]).dot(n) > 0.0;
  }
  if (!ok) {
    std::ostringstream os;
    os.precision(9);
    os << "face " << f << " of mesh '" << mesh.mName.C_Str() << "' has " << face.mNumIndices
       << " vertices and is not a planar convex polygon, so it cannot be split safely:";
    for (const auto& x : p) os << " (" << x.x() << " " << x.y() << " " << x.z() << ")";
    os << "; export the surface as triangles";
    fail(path, os.str());
  }
  for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
    out.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[k]),
                             base + static_cast<int>(face.mIndices[k + 1])});
  ++out.splitPolygons;
}

void addMesh(const std::filesystem::path& path, const aiMesh& mesh, const aiMatrix4x4& transform, double scale,
             Collected& out)
{
  const int base = static_cast<int>(out.vertices.size());
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D x = transform * mesh.mVertices[v];
    out.vertices.push_back(scale * Eigen::Vector3d(x.x, x.y, x.z));
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices == 3) {
      out.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                               base + static_cast<int>(face.mIndices[2])});
    } else if (face.mNumIndices > 3) {
      addPolygon(path, mesh, f, base, out);
    } else {
      fail(path, "face " + std::to_string(f) + " of mesh '" + mesh.mName.C_Str() + "' is a " +
                     (face.mNumIndices == 2 ? "line" : "point") +
                     ", not a surface triangle; remove the lines and points from the file");
    }
  }
}

void addNode(const std::filesystem::path& path, const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             double scale, Collected& out, std::vector<bool>& seen)
{
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const unsigned i = node.mMeshes[m];
    if (i >= scene.mNumMeshes || seen[i]) continue;
    seen[i] = true;
    addMesh(path, *scene.mMeshes[i], transform, scale, out);
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) addNode(path, scene, *node.mChildren[c], transform, scale, out, seen);
}

}  // namespace

TriangleMesh readTriangleMesh(const std::filesystem::path& path, double scale, TriangleMeshOptions options)
{
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    std::ostringstream os;
    os << "the scale " << scale
       << " must be positive and finite (it multiplies the file's coordinates: 0.001 for a file in millimetres)";
    fail(path, os.str());
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "no such file");
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "is not a regular file");
  const std::string extension = lowerExtension(path);
  if (extension != ".stl" && extension != ".obj")
    fail(path, "has the extension '" + extension + "'; gcsph reads triangle meshes from STL (.stl) and OBJ (.obj) files");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (!in || ec) fail(path, "cannot be opened for reading (check its permissions)");
  if (size == 0) fail(path, "is empty: it holds no triangles");
  std::string head(static_cast<std::size_t>(std::min<std::uintmax_t>(size, 500)), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (!in) fail(path, "cannot be read");
  if (extension == ".stl" && !looksLikeAsciiStl(head)) checkBinaryStlSize(path, size, head);

  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_JoinIdenticalVertices);
  if (!scene) fail(path, std::string("cannot be read as ") + (extension == ".stl" ? "STL" : "OBJ") + ": " +
                             importer.GetErrorString());
  if (scene->mNumMeshes == 0 || !scene->mRootNode) fail(path, "holds no meshes (no triangles)");

  Collected data;
  std::vector<bool> seen(scene->mNumMeshes, false);
  addNode(path, *scene, *scene->mRootNode, aiMatrix4x4(), scale, data, seen);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)  // meshes no node places: as they are
    if (!seen[m]) addMesh(path, *scene->mMeshes[m], aiMatrix4x4(), scale, data);
  if (data.triangles.empty()) fail(path, "holds no triangles");
  if (data.splitPolygons > 0)
    options.notes.insert(options.notes.begin(), "split " + std::to_string(data.splitPolygons) +
                                                    " planar convex polygons of the file into triangles");
  return TriangleMesh(std::move(data.vertices), std::move(data.triangles), path.string(), std::move(options));
}

}  // namespace gcsph::geometry
