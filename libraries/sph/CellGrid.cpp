#include "sph/CellGrid.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace gcsph::sph {

template <class Real>
CellGrid<Real> CellGrid<Real>::make(const PeriodicBox<Real>& box, Real supportRadius, Real skinFraction, int reach)
{
  if (!(supportRadius > Real(0)) || !std::isfinite(supportRadius)) {
    std::ostringstream os;
    os << "neighbour search: the support radius must be positive and finite, got " << supportRadius
       << " (check the kernel support and delta0 in system/sphSchemes and system/particleDict)";
    throw core::Error(os.str());
  }
  if (!(skinFraction >= Real(0)) || !std::isfinite(skinFraction)) {
    std::ostringstream os;
    os << "neighbour search: the skin fraction must be >= 0, got " << skinFraction;
    throw core::Error(os.str());
  }
  if (reach < 1 || reach > maxReach) {
    std::ostringstream os;
    os << "neighbour search: the cells per support radius must be 1 to " << maxReach << ", got " << reach
       << " (neighbourCellsPerSupport in system/sphSchemes)";
    throw core::Error(os.str());
  }
  static constexpr char axisName[3] = {'x', 'y', 'z'};
  // reach cells of size `target` span R (1 + skinFraction).
  const Real span = supportRadius * (Real(1) + skinFraction);
  const Real target = span / Real(reach);
  const Real minCell = supportRadius / Real(reach);
  CellGrid g;
  g.box = box;
  g.supportRadius = supportRadius;
  g.reach = reach;
  double cells = 1.0;
  for (int k = 0; k < 3; ++k) {
    const Real l = box.length[k];
    if (!(l >= Real(0)) || !std::isfinite(l) || !std::isfinite(box.lower[k])) {
      std::ostringstream os;
      os << "neighbour search: the domain box has length " << l << " and lower corner " << box.lower[k]
         << " along " << axisName[k] << "; lengths must be finite and >= 0 (check the domain box in "
         << "system/particleDict)";
      throw core::Error(os.str());
    }
    if (box.periodic[k]) {
      // Two images of one neighbour are L apart: both lie within R of a particle when L < 2R,
      // and the minimum image would keep only one of them. A relative 1e-6 allows for the
      // rounding of L = 2R written as lengths (0.3 against 2 x 3 x 0.05): the pairs it lets
      // through lie in a sliver 1e-6 R wide at the edge of the support, where W ~ 0.
      if (l < 2 * supportRadius * Real(1 - 1e-6)) {
        std::ostringstream os;
        os << "neighbour search: the periodic length along " << axisName[k] << " (" << l
           << ") is shorter than twice the support radius (2 x " << supportRadius
           << "): a particle would interact with two images of the same neighbour, and the minimum image "
           << "keeps only one. Make the periodic domain at least two support radii long or make that axis "
           << "non-periodic";
        throw core::Error(os.str());
      }
      // Cells tile the period exactly; floor() >= 1 because l >= 2R. If target > l (only
      // with a skin) the one cell is l wide, which is >= R, but the skin is then smaller.
      const double n = std::max(1.0, std::floor(static_cast<double>(l) / static_cast<double>(target)));
      cells *= n;
      if (cells > double(std::numeric_limits<Index>::max() - 2)) break;
      g.dims[k] = static_cast<int>(n);
      g.cellSize[k] = static_cast<Real>(static_cast<double>(l) / n);
      // Rounding of l / n may fall a hair below R / reach: then use one cell fewer.
      if (g.cellSize[k] < minCell && g.dims[k] > 1) {
        --g.dims[k];
        g.cellSize[k] = static_cast<Real>(static_cast<double>(l) / g.dims[k]);
      }
      g.origin[k] = box.lower[k];
    } else {
      const double n = std::ceil(static_cast<double>(l) / static_cast<double>(target)) + 2.0 * reach;
      cells *= n;
      if (cells > double(std::numeric_limits<Index>::max() - 2)) break;
      g.dims[k] = static_cast<int>(n);
      g.cellSize[k] = target;
      g.origin[k] = box.lower[k] - Real(reach) * target;
    }
    g.invCellSize[k] = Real(1) / g.cellSize[k];
  }
  if (!(cells > double(std::numeric_limits<Index>::max() - 2))) {
    const Real halfSkin = Real(0.5) * g.skin();
    for (int k = 0; k < 3; ++k) {
      const Real extent = std::abs(g.origin[k]) + Real(g.dims[k]) * g.cellSize[k];
      g.cullMargin[k] = halfSkin + Real(1e-3) * g.cellSize[k] + Real(16) * std::numeric_limits<Real>::epsilon() * extent;
    }
  }
  if (cells > double(std::numeric_limits<Index>::max() - 2)) {
    std::ostringstream os;
    os << "neighbour search: the domain box (" << box.length[0] << " x " << box.length[1] << " x " << box.length[2]
       << ") needs more than 2^31 cells of size " << target
       << "; shrink the domain box in system/particleDict to the region particles can reach";
    throw core::Error(os.str());
  }
  return g;
}

template struct CellGrid<float>;
template struct CellGrid<double>;

}  // namespace gcsph::sph
