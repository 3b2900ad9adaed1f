#include "geometry/Shape.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <sstream>

namespace gcsph::geometry {

void checkSamplingSpacing(double delta0, double area, const std::string& what)
{
  std::ostringstream os;
  os.precision(10);
  if (!(delta0 > 0.0) || !std::isfinite(delta0)) {
    os << what << ": the particle spacing delta0 = " << delta0 << " must be positive and finite";
    throw core::Error(os.str());
  }
  const double count = area / (delta0 * delta0);
  if (count > 1e8) {
    os << what << ": delta0 = " << delta0 << " would put about " << count << " particles on a surface of area " << area
       << "; check the units of delta0 and of the geometry (SI, metres)";
    throw core::Error(os.str());
  }
}

Eigen::Vector3d unitDirection(const Eigen::Vector3d& direction, const std::string& what)
{
  const double n = direction.norm();
  if (!(n > 0.0) || !std::isfinite(n)) {
    std::ostringstream os;
    os << what << ": the direction (" << direction.x() << " " << direction.y() << " " << direction.z()
       << ") must be non-zero and finite";
    throw core::Error(os.str());
  }
  return direction / n;
}

}  // namespace gcsph::geometry
