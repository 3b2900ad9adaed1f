#pragma once
// OperatorFields<Real>: what every corrected operator reads besides the field itself:
// the volumes V_j = m_j / rho_j and the correction tensors B (10) and Bhat (11) of the
// correction pass (CorrectionTensors.hpp), all indexed by particle.
#include "parallel/Span.hpp"
#include "sph/SymTensor3.hpp"

namespace gcsph::sph {

template <class Real>
struct OperatorFields {
  parallel::Span<const Real> volumes{};
  parallel::Span<const SymTensor3<Real>> b{};
  parallel::Span<const SymTensor3<Real>> bhat{};  // only the Laplacians read it
};

}  // namespace gcsph::sph
