#pragma once
// checkDomain: every particle must bin into the cell grid. Particles outside it (beyond
// the one-cell margin on a non-periodic axis) or with a NaN/infinite coordinate are
// reported by a DomainCheckError carrying their count and the first one's index and
// position; they are never dropped or wrapped (a periodic axis wraps by design, so only
// non-finite coordinates fail there).
#include "parallel/Algorithms.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/CellGrid.hpp"
#include "sph/DomainCheckError.hpp"

#include <cstdint>

namespace gcsph::sph {

// keys[i] = grid.key(positions[i]) (SortByCell.hpp computes them); throws DomainCheckError
// if any is CellGrid::invalidKey. Costs one reduction when all particles are inside.
template <class Real>
void checkDomain(const parallel::Exec& exec, const CellGrid<Real>& grid, parallel::Span<const std::uint32_t> keys,
                 parallel::Span<const Vec3<Real>> positions, parallel::Workspace& ws);

}  // namespace gcsph::sph
