#pragma once
// HydrodynamicLoads<Real>: the bodies' hydrodynamic loads (31)-(32) as BodyLoads on the
// host (pressure and viscous parts; contact and gravity left zero for the caller), from
// the particle fields of one stage (SurfaceTraction.hpp says how). Owns the device scratch
// (centres, per-body sums, the segmented reduction's arrays): after the first call for a
// given particle and body count it allocates nothing.
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Index.hpp"
#include "parallel/SumByKey.hpp"
#include "solids/RigidBody.hpp"
#include "solids/SurfaceTraction.hpp"
#include "sph/PeriodicBox.hpp"

#include <vector>

namespace gcsph::solids {

template <class Real> class HydrodynamicLoads {
public:
  explicit HydrodynamicLoads(parallel::Backend space);

  // The loads on each of `bodies` (moments about body.state.position) from the n particles
  // of `in` (exec's memory space, n entries per span). Throws core::Error when a
  // solidSurface particle's bodyId is not one of the bodies.
  std::vector<BodyLoads> operator()(const parallel::Exec& exec, Index n, const SurfaceTractionInputs<Real>& in,
                                    const std::vector<RigidBody>& bodies, const sph::PeriodicBox<Real>& box = {});

private:
  parallel::SumByKey sum_;
  parallel::DeviceArray<Vec3d> centres_;
  parallel::DeviceArray<BodyLoadSums> sums_;
  std::vector<Vec3d> centresHost_;
  std::vector<BodyLoadSums> sumsHost_;
};

extern template class HydrodynamicLoads<float>;
extern template class HydrodynamicLoads<double>;

}  // namespace gcsph::solids
