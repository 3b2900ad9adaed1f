// The launcher of CoveredSymmetryParticles.hpp (a kernel source: nvcc compiles it with CUDA on).
#include "solids/CoveredSymmetryParticles.hpp"

#include "parallel/ParallelFor.hpp"

#include <stdexcept>
#include <string>

namespace gcsph::solids {

template <class Real>
void markCoveredSymmetryParticles(const parallel::Exec& exec, const sph::CsrNeighbourView<Real>& nv,
                                  const CoveredSymmetryInputs<Real>& in, const CoveredSymmetryOutputs<Real>& out)
{
  const Index n = nv.size();
  for (const Index got : {in.kind.size(), in.normal.size(), out.covered.size(), out.p.size(), out.rho.size(),
                          out.velocity.size()})
    if (got != n)
      throw std::invalid_argument("markCoveredSymmetryParticles: an array has " + std::to_string(got) +
                                  " entries for " + std::to_string(n) + " particles");
  parallel::parallelFor(exec, n, MarkCoveredSymmetry<Real, sph::CsrNeighbourView<Real>>{nv, in, out});
}

template void markCoveredSymmetryParticles<float>(const parallel::Exec&, const sph::CsrNeighbourView<float>&,
                                                  const CoveredSymmetryInputs<float>&,
                                                  const CoveredSymmetryOutputs<float>&);
template void markCoveredSymmetryParticles<double>(const parallel::Exec&, const sph::CsrNeighbourView<double>&,
                                                   const CoveredSymmetryInputs<double>&,
                                                   const CoveredSymmetryOutputs<double>&);

} // namespace gcsph::solids
