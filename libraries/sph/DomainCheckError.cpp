#include "sph/DomainCheckError.hpp"

#include <sstream>

namespace gcsph::sph {

namespace {
std::string describe(Index count, Index firstIndex, const std::array<double, 3>& x, const std::array<double, 3>& lower,
                     const std::array<double, 3>& upper)
{
  std::ostringstream os;
  os.precision(9);
  os << "neighbour search: " << count << (count == 1 ? " particle is" : " particles are")
     << " outside the domain or have a non-finite position; the first is particle " << firstIndex << " at (" << x[0]
     << ' ' << x[1] << ' ' << x[2] << "). The cells cover (" << lower[0] << ' ' << lower[1] << ' ' << lower[2]
     << ") to (" << upper[0] << ' ' << upper[1] << ' ' << upper[2]
     << ") on the non-periodic axes (the domain box plus one cell). A NaN position means the run "
        "diverged (reduce the time step / CFL number); a particle outside means the domain box in "
        "system/particleDict is too small or a wall let particles through";
  return os.str();
}
}  // namespace

DomainCheckError::DomainCheckError(Index count, Index firstIndex, std::array<double, 3> firstPosition,
                                   std::array<double, 3> lower, std::array<double, 3> upper)
  : core::Error(describe(count, firstIndex, firstPosition, lower, upper)),
    count_(count),
    firstIndex_(firstIndex),
    firstPosition_(firstPosition)
{
}

}  // namespace gcsph::sph
