#pragma once
// The axis-aligned domain box of a case and the condition on each of its six faces
// (constant/boundaryConditions): noSlip | movingWall U | symmetry | periodic (paired).
#include "parallel/Vec3.hpp"

#include <array>
#include <string>
#include <string_view>

namespace gcsph::geometry {

enum class FaceCondition { noSlip, movingWall, symmetry, periodic };

std::string_view faceConditionName(FaceCondition c);

struct FaceSpec {
  FaceCondition type = FaceCondition::noSlip;
  Vec3d wallVelocity{};  // movingWall only (NUMERICS.md 2.5: the Dirichlet velocity)
};

// Faces in the order xMin, xMax, yMin, yMax, zMin, zMax (face = 2 * axis + side).
constexpr std::array<std::string_view, 6> faceNames{"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

struct BoxDomain {
  Vec3d min{};
  Vec3d max{};
  std::array<FaceSpec, 6> faces{};

  Vec3d length() const { return max - min; }
  bool periodic(int axis) const { return faces[2 * axis].type == FaceCondition::periodic; }
  // The unit normal of a face pointing into the domain (into the fluid).
  static Vec3d inwardNormal(int face);
  // Checks min < max and that periodic faces come in pairs; throws core::Error naming the
  // face otherwise.
  void validate() const;
};

}  // namespace gcsph::geometry
