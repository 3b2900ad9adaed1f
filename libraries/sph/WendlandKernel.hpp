#pragma once
// Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012, table 1) in 3-D, as an SphKernel:
//   W(q) = 21/(16 pi h^3) (1 - q/2)^4 (2q + 1),  0 <= q < 2,  0 beyond,   q = r/h, R = 2h,
//   dW/dr = 21/(16 pi h^4) (-5 q) (1 - q/2)^3.
// Not used by the paper's cases; it shows that a kernel is a template parameter and gives
// the tests a second kernel with a different support.
#include "parallel/Macros.hpp"

namespace gcsph::sph {

template <class Real>
class WendlandC2Kernel {
public:
  using RealType = Real;
  static constexpr Real kappa = Real(2);

  WendlandC2Kernel() = default;
  GCSPH_HD explicit constexpr WendlandC2Kernel(Real h)
      : h_(h), invH_(Real(1) / h), sigma_(Real(21.0 / (16.0 * 3.14159265358979323846)) / (h * h * h)),
        sigmaOverH_(Real(21.0 / (16.0 * 3.14159265358979323846)) / (h * h * h * h))
  {
  }

  GCSPH_HD constexpr Real h() const { return h_; }
  GCSPH_HD constexpr Real supportRadius() const { return kappa * h_; }
  GCSPH_HD constexpr Real w(Real r) const
  {
    const Real q = r * invH_;
    if (!(q < Real(2))) return Real(0);
    const Real a = Real(1) - Real(0.5) * q;
    const Real a2 = a * a;
    return sigma_ * a2 * a2 * (Real(2) * q + Real(1));
  }
  GCSPH_HD constexpr Real dwdr(Real r) const
  {
    const Real q = r * invH_;
    if (!(q < Real(2))) return Real(0);
    const Real a = Real(1) - Real(0.5) * q;
    return -Real(5) * sigmaOverH_ * q * a * a * a;
  }

private:
  Real h_{1};
  Real invH_{1};
  Real sigma_{};
  Real sigmaOverH_{};
};

}  // namespace gcsph::sph
