// Explicit instantiations of the correction pass and the corrected operators for the
// production configuration: QuinticKernel, float and double, both neighbour views
// (CellWalkView, CsrNeighbourView). A KERNEL_SOURCE: with CUDA on, nvcc compiles every
// pass for the device here once, so register use and compile errors of the kernels show
// up in the library build, not first in an application. Other kernels or views are
// instantiated implicitly where they are used (a kernel translation unit of the caller).
#include "sph/CellWalkView.hpp"
#include "sph/CorrectedGradient.hpp"
#include "sph/CorrectedLaplacian.hpp"
#include "sph/CorrectedVectorGradient.hpp"
#include "sph/CorrectedVectorLaplacian.hpp"
#include "sph/CorrectionTensors.hpp"
#include "sph/CsrNeighbourView.hpp"
#include "sph/Divergence.hpp"
#include "sph/Interpolation.hpp"
#include "sph/MorrisLaplacian.hpp"
#include "sph/QuinticKernel.hpp"
#include "sph/RawGradient.hpp"

namespace gcsph::sph {

using parallel::Exec;
using parallel::Span;

#define GCSPH_SPH_INSTANTIATE_OPERATORS(Real, Kernel, View)                                                              \
  template CorrectionFallbacks computeCorrectionTensors<Real, Kernel, View>(                                             \
      const Exec&, const Kernel&, const View&, Span<const Real>, ParticleRange, const CorrectionOutput<Real>&,            \
      parallel::Workspace&, const CorrectionSettings&);                                                                  \
  template void correctedGradient<Real, Kernel, View>(const Exec&, const Kernel&, const View&,                           \
                                                      const OperatorFields<Real>&, Span<const Real>, ParticleRange,      \
                                                      Span<Vec3<Real>>);                                                 \
  template void correctedVectorGradient<Real, Kernel, View>(const Exec&, const Kernel&, const View&,                     \
                                                            const OperatorFields<Real>&, Span<const Vec3<Real>>,         \
                                                            ParticleRange, Span<Mat3<Real>>);                            \
  template void correctedDivergence<Real, Kernel, View>(const Exec&, const Kernel&, const View&,                         \
                                                        const OperatorFields<Real>&, Span<const Vec3<Real>>,             \
                                                        ParticleRange, Span<Real>);                                      \
  template void correctedLaplacian<Real, Kernel, View>(const Exec&, const Kernel&, const View&,                          \
                                                       const OperatorFields<Real>&, Span<const Real>,                    \
                                                       Span<const Vec3<Real>>, ParticleRange, Span<Real>);               \
  template void correctedVectorLaplacian<Real, Kernel, View>(                                                            \
      const Exec&, const Kernel&, const View&, const OperatorFields<Real>&, Span<const Vec3<Real>>,                      \
      Span<const Mat3<Real>>, ParticleRange, Span<Vec3<Real>>);                                                          \
  template void rawGradient<Real, Kernel, View>(const Exec&, const Kernel&, const View&, Span<const Real>,              \
                                                Span<const Real>, ParticleRange, Span<Vec3<Real>>);                      \
  template void morrisLaplacian<Real, Kernel, View>(const Exec&, const Kernel&, const View&, Span<const Real>,           \
                                                    Span<const Real>, ParticleRange, Span<Real>);

GCSPH_SPH_INSTANTIATE_OPERATORS(float, QuinticKernel<float>, CsrNeighbourView<float>)
GCSPH_SPH_INSTANTIATE_OPERATORS(double, QuinticKernel<double>, CsrNeighbourView<double>)
GCSPH_SPH_INSTANTIATE_OPERATORS(float, QuinticKernel<float>, CellWalkView<float>)
GCSPH_SPH_INSTANTIATE_OPERATORS(double, QuinticKernel<double>, CellWalkView<double>)

// Interpolation needs forEachNeighbourOfPoint, which only the cell walk provides.
template Index correctedInterpolation<float, QuinticKernel<float>, CellWalkView<float>>(
    const Exec&, const QuinticKernel<float>&, const CellWalkView<float>&, Span<const float>, Span<const float>,
    Span<const Vec3<float>>, Span<const Vec3<float>>, Span<float>, parallel::Workspace&);
template Index correctedInterpolation<double, QuinticKernel<double>, CellWalkView<double>>(
    const Exec&, const QuinticKernel<double>&, const CellWalkView<double>&, Span<const double>, Span<const double>,
    Span<const Vec3<double>>, Span<const Vec3<double>>, Span<double>, parallel::Workspace&);

#undef GCSPH_SPH_INSTANTIATE_OPERATORS

}  // namespace gcsph::sph
