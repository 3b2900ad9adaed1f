#pragma once
// Writing small STL (ASCII, binary) and OBJ files for the reader tests, into a temporary
// folder that the test removes again, so that no mesh file lives in git.
#include "MeshBuilders.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

namespace gcsph::geometry::test {

// A fresh folder under the system's temporary folder, named after the running test.
class TemporaryFolder {
public:
  TemporaryFolder()
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("gcsphMesh-" + std::string(info ? info->name() : "test") + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder()
  {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

inline Eigen::Vector3d facetNormal(const MeshData& m, const Triangle& t)
{
  const Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
  return n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
}

inline void writeAsciiStl(const std::filesystem::path& path, const MeshData& m)
{
  std::ofstream os(path);
  os.precision(9);
  os << "solid test\n";
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d n = facetNormal(m, t);
    os << "  facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n    outer loop\n";
    for (int v : t) os << "      vertex " << m.vertices[v].x() << " " << m.vertices[v].y() << " " << m.vertices[v].z() << "\n";
    os << "    endloop\n  endfacet\n";
  }
  os << "endsolid test\n";
}

// 80-byte header (not starting with "solid"), uint32 count, per triangle 12 floats and a
// uint16 (little-endian, as the machines we build on).
inline void writeBinaryStl(const std::filesystem::path& path, const MeshData& m)
{
  std::ofstream os(path, std::ios::binary);
  char header[80] = {};
  std::strncpy(header, "binary STL written by the gcsph tests", sizeof header - 1);
  os.write(header, 80);
  const auto count = static_cast<std::uint32_t>(m.triangles.size());
  os.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d n = facetNormal(m, t);
    float f[12] = {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) f[3 + 3 * k + c] = static_cast<float>(m.vertices[t[k]][c]);
    os.write(reinterpret_cast<const char*>(f), sizeof f);
    const std::uint16_t attribute = 0;
    os.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

// Faces as given (1-based indices); `faces` may hold polygons.
inline void writeObj(const std::filesystem::path& path, const std::vector<Eigen::Vector3d>& vertices,
                     const std::vector<std::vector<int>>& faces)
{
  std::ofstream os(path);
  os.precision(9);
  os << "# written by the gcsph tests\no test\n";
  for (const auto& v : vertices) os << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : faces) {
    os << "f";
    for (int i : f) os << " " << i + 1;
    os << "\n";
  }
}

inline void writeObj(const std::filesystem::path& path, const MeshData& m)
{
  std::vector<std::vector<int>> faces;
  for (const auto& t : m.triangles) faces.push_back({t[0], t[1], t[2]});
  writeObj(path, m.vertices, faces);
}

// The mesh with its coordinates rounded to float, as assimp stores them.
inline MeshData roundedToFloat(MeshData m)
{
  // Through a volatile float: with GCC 12 at -O2/-O3, both Eigen's cast<float>().cast<double>()
  // and a plain static_cast round trip were seen to leave some coordinates unrounded.
  for (auto& v : m.vertices)
    for (int c = 0; c < 3; ++c) {
      volatile float f = static_cast<float>(v[c]);
      v[c] = f;
    }
  return m;
}

}  // namespace gcsph::geometry::test
