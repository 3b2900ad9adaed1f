#pragma once
// DomainCheckError: particles the neighbour search cannot bin, reported rather than
// dropped or wrapped (a particle outside the domain on a non-periodic axis is a sign of an
// unstable run or a wrong domain box, and hiding it would corrupt the result silently).
#include "core/Error.hpp"
#include "parallel/Index.hpp"

#include <array>

namespace gcsph::sph {

class DomainCheckError : public core::Error {
public:
  // count: how many particles are outside the grid or have a non-finite position;
  // firstIndex: the lowest such index (in the order the caller passed the positions);
  // firstPosition: its position; lower/upper: the box the grid covers, margin included.
  DomainCheckError(Index count, Index firstIndex, std::array<double, 3> firstPosition, std::array<double, 3> lower,
                   std::array<double, 3> upper);

  Index count() const { return count_; }
  Index firstIndex() const { return firstIndex_; }
  const std::array<double, 3>& firstPosition() const { return firstPosition_; }

private:
  Index count_;
  Index firstIndex_;
  std::array<double, 3> firstPosition_;
};

}  // namespace gcsph::sph
