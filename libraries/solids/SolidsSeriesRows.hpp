#pragma once
// A body's record (<time>/solids, SolidsState.hpp) as a row and a header of its time series
// postProcessing/solids/<startTime>/<body>.dat (io/SolidsSeries.hpp): what gcsphSolve writes,
// coupled or pure DEM.
#include "io/SolidsSeries.hpp"
#include "solids/SolidsState.hpp"

#include <Eigen/Core>

namespace gcsph::solids {

// The row at `time`: the body's state and its loads.
io::SolidsSeriesRow seriesRow(double time, const BodyRecord& record);

// The header: the body's name, density, volume, mass, A_p, l_c, the fluid's rho and nu (0
// without fluid) and the gravity on the solids.
io::SolidsSeriesHeader seriesHeader(const BodyRecord& record, double fluidDensity, double nu,
                                    const Eigen::Vector3d& gravity);

} // namespace gcsph::solids
