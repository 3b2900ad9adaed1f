#include "geometry/BoxDomain.hpp"

#include "core/Error.hpp"

#include <sstream>

namespace gcsph::geometry {

std::string_view faceConditionName(FaceCondition c)
{
  switch (c) {
    case FaceCondition::noSlip: return "noSlip";
    case FaceCondition::movingWall: return "movingWall";
    case FaceCondition::symmetry: return "symmetry";
    case FaceCondition::periodic: return "periodic";
  }
  return "unknown";
}

Vec3d BoxDomain::inwardNormal(int face)
{
  Vec3d n{};
  n[face / 2] = (face % 2 == 0) ? 1.0 : -1.0;
  return n;
}

void BoxDomain::validate() const
{
  const Vec3d l = length();
  for (int a = 0; a < 3; ++a) {
    if (!(l[a] > 0.0)) {
      std::ostringstream os;
      os.precision(10);
      os << "domain box: max must exceed min along " << "xyz"[a] << " (min " << min[a] << ", max " << max[a] << ")";
      throw core::Error(os.str());
    }
    const bool lo = faces[2 * a].type == FaceCondition::periodic;
    const bool hi = faces[2 * a + 1].type == FaceCondition::periodic;
    if (lo != hi)
      throw core::Error("boundary face " + std::string(faceNames[lo ? 2 * a : 2 * a + 1]) +
                        " is periodic but its pair " + std::string(faceNames[lo ? 2 * a + 1 : 2 * a]) +
                        " is not: periodic faces come in pairs");
  }
}

}  // namespace gcsph::geometry
