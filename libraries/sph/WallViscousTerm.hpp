#pragma once
// Where n.(nu lap^c u)_i of (25) comes from (sphSchemes wallViscousTerm):
//   boundary:  lap^c u of the boundary particle itself, over all its neighbours (the paper);
//   fluidMean: the kernel-weighted mean over the fluid neighbours j of n_i.lap^c u_j, the
//              fluid's own Laplacian (fuller support, better conditioned), O(delta0) off;
//   none:      0 (the term dropped, as most WCSPH wall treatments do).
#include <cstdint>

namespace gcsph::sph {

enum class WallViscousTerm : std::int32_t { boundary, fluidMean, none };

} // namespace gcsph::sph
