#pragma once
// The quintic spline kernel (6) with the signs corrected by NUMERICS.md ("Kernel (6)"):
//   W(q) = sigma [ (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5 ]  0 <= q < 1
//        = sigma [ (3-q)^5 - 6 (2-q)^5 ]               1 <= q < 2
//        = sigma (3-q)^5                               2 <= q < 3,   0 beyond,
// q = r/h, support R = 3h. sigma = 1/(120 pi h^3) in 3-D (the paper's 3/(359 pi h^3) is a
// misprint); 2-D 7/(478 pi h^2), 1-D 1/(120 h) are given for the normalisation tests.
#include "parallel/Macros.hpp"

namespace gcsph::sph {

// Dimensionless shape w(q) = W / sigma and its derivative dw/dq.
template <class Real>
GCSPH_HD constexpr Real quinticShape(Real q)
{
  if (!(q < Real(3))) return Real(0);
  const Real a = Real(3) - q;
  const Real a2 = a * a;
  Real w = a2 * a2 * a;
  if (q < Real(2)) {
    const Real b = Real(2) - q;
    const Real b2 = b * b;
    w -= Real(6) * b2 * b2 * b;
    if (q < Real(1)) {
      const Real c = Real(1) - q;
      const Real c2 = c * c;
      w += Real(15) * c2 * c2 * c;
    }
  }
  return w;
}

template <class Real>
GCSPH_HD constexpr Real quinticShapeDerivative(Real q)
{
  if (!(q < Real(3))) return Real(0);
  const Real a = Real(3) - q;
  const Real a2 = a * a;
  Real d = -Real(5) * a2 * a2;
  if (q < Real(2)) {
    const Real b = Real(2) - q;
    const Real b2 = b * b;
    d += Real(30) * b2 * b2;
    if (q < Real(1)) {
      const Real c = Real(1) - q;
      const Real c2 = c * c;
      d -= Real(75) * c2 * c2;
    }
  }
  return d;
}

inline constexpr double quinticPi = 3.14159265358979323846;

// Normalisations sigma such that int W dV = 1 in 3, 2 and 1 dimensions.
template <class Real>
GCSPH_HD constexpr Real quinticSigma3D(Real h)
{
  return Real(1.0 / (120.0 * quinticPi)) / (h * h * h);
}
template <class Real>
GCSPH_HD constexpr Real quinticSigma2D(Real h)
{
  return Real(7.0 / (478.0 * quinticPi)) / (h * h);
}
template <class Real>
GCSPH_HD constexpr Real quinticSigma1D(Real h)
{
  return Real(1.0 / 120.0) / h;
}

// The 3-D quintic kernel as an SphKernel.
template <class Real>
class QuinticKernel {
public:
  using RealType = Real;
  static constexpr Real kappa = Real(3);  // R = kappa h

  QuinticKernel() = default;
  GCSPH_HD explicit constexpr QuinticKernel(Real h)
      : h_(h), invH_(Real(1) / h), sigma_(quinticSigma3D(h)), sigmaOverH_(quinticSigma3D(h) / h)
  {
  }

  GCSPH_HD constexpr Real h() const { return h_; }
  GCSPH_HD constexpr Real supportRadius() const { return kappa * h_; }
  GCSPH_HD constexpr Real w(Real r) const { return sigma_ * quinticShape(r * invH_); }
  // dW/dr (<= 0): grad W_ij = dwdr(r) e_ij.
  GCSPH_HD constexpr Real dwdr(Real r) const { return sigmaOverH_ * quinticShapeDerivative(r * invH_); }

private:
  Real h_{1};
  Real invH_{1};
  Real sigma_{};
  Real sigmaOverH_{};
};

}  // namespace gcsph::sph
