#pragma once
// The corrected gradient (12) and the corrected Laplacian (11)+(13) of the velocity in ONE
// neighbour pass (issue 7: every pass costs about the same, the neighbour walk, so the win
// is fewer walks). The operators of CorrectedVectorGradient.hpp and
// CorrectedVectorLaplacian.hpp, rearranged:
//   (grad^c u_i)_ab = G_ab = sum_c B_ac sum_j V_j (grad W_ij)_c (u_j - u_i)_b          (12)
//   lap^c u_i = sum_j w_j [ (u_i - u_j)/r - G^T e_ij ],  w_j = 2 V_j dW/dr e^T Bhat_i e,
// and G^T e_ij is linear in e_ij, so the Laplacian separates into two sums that need no G:
//   A = sum_j w_j (u_i - u_j)/r,   c = sum_j w_j e_ij,   lap^c u_i = A - G^T c,
// accumulated beside the raw sum of (12) and combined in finish(), where G is known.
//
// Precision: A and c are summed in double whatever Real is. A and G^T c are each of the
// size |G| sum_j |w_j| (at a wall, where c does not vanish, many times lap u), and their
// difference is lap u, while the two passes subtract pair by pair before summing. With A
// and c summed in float the fused Laplacian missed the float exactness tolerance (1e-4;
// LaplacianExactnessTest) at a flat wall, 1.1e-4 for a linear field (the two passes:
// 8.9e-5), and on the sphere's surface layer, 4.4e-3 against 2e-3 for a quadratic one
// (two passes: 1.2e-3); summed in double, 8.7e-5 and 1.2e-3: as exact as the two passes
// (tests/sph/VelocityDerivativesTest.cpp). Per pair that is 6 conversions and 6 double
// additions beside ~50 float operations in a pass bound by the neighbour walk.
//
// Accumulators: 9 (raw G, Real) + 3 + 3 (A, c, double) per particle, with u_i and Bhat_i
// (9) held; one read of V_j and u_j per neighbour, where the two passes had 9 and 3
// accumulators and read V_j, u_j twice.
#include "parallel/Exec.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "sph/KernelConcept.hpp"
#include "sph/MirrorPlanes.hpp"
#include "sph/Mat3.hpp"
#include "sph/OperatorFields.hpp"
#include "sph/PairPass.hpp"
#include "sph/SymTensor3.hpp"

namespace gcsph::sph {

template <class Real> struct VelocityDerivativesOutput {
  parallel::Span<Mat3<Real>> grad{}; // (grad^c u)_ab = d u_b / d x_a
  parallel::Span<Vec3<Real>> lap{};  // lap^c u, component by component
};

// lap^c u = A - G^T c from the two double sums and G (above), rounded to Real once.
template <class Real>
GCSPH_HD Vec3<Real> separatedLaplacian(const Vec3<double>& a, const Vec3<double>& c, const Mat3<Real>& g)
{
  const Mat3<double> gd{g.r0.template cast<double>(), g.r1.template cast<double>(), g.r2.template cast<double>()};
  return (a - transposeTimes(gd, c)).template cast<Real>();
}

template <class Real, SphKernel K> struct VelocityDerivativesEvaluator {
  using RealType = Real;
  struct Accumulator {
    Mat3<Real> g;   // sum_j V_j grad W_ij (x) (u_j - u_i), before B
    Vec3<double> a; // sum_j w_j (u_i - u_j) / r
    Vec3<double> c; // sum_j w_j e_ij
    Vec3<Real> ui;
    SymTensor3<Real> bhat;
  };

  K kernel;
  OperatorFields<Real> fields;
  parallel::Span<const Vec3<Real>> u;
  VelocityDerivativesOutput<Real> out;

  GCSPH_HD Accumulator begin(Index i) const
  {
    return Accumulator{Mat3<Real>{}, Vec3<double>{}, Vec3<double>{}, u[i], fields.bhat[i]};
  }
  GCSPH_HD void pair(Accumulator& acc, Index i, Index j, const Vec3<Real>& rij, Real r) const
  {
    pairMirrored(acc, i, j, rij, r, 0u);
  }
  // j's mirror image (MirroredNeighbourView.hpp): u_j reflected along mirrorAxes.
  GCSPH_HD void pairMirrored(Accumulator& acc, Index, Index j, const Vec3<Real>& rij, Real r, unsigned mirrorAxes) const
  {
    const Real vj = fields.volumes[j];
    const Real dw = kernel.dwdr(r);
    const Vec3<Real> du = reflected(u[j], mirrorAxes) - acc.ui;
    acc.g.addOuter((vj * dw / r) * rij, du);
    const Real invR = Real(1) / r;
    const Vec3<Real> e = rij * invR;
    const Real w = Real(2) * vj * dw * acc.bhat.quadraticForm(e);
    acc.a -= (w * invR * du).template cast<double>(); // each term rounded once, summed in double
    acc.c += (w * e).template cast<double>();
  }
  GCSPH_HD void finish(Index i, const Accumulator& acc) const
  {
    const Mat3<Real> g = fields.b[i] * acc.g;
    out.grad[i] = g;
    out.lap[i] = separatedLaplacian(acc.a, acc.c, g);
  }
};

// grad^c u and lap^c u of every particle of `range` (B, Bhat of the correction pass for
// the range, V for every particle).
template <class Real, SphKernel K, class NV>
void velocityDerivatives(const parallel::Exec& exec, const K& kernel, const NV& nv, const OperatorFields<Real>& fields,
                         parallel::Span<const Vec3<Real>> u, ParticleRange range,
                         const VelocityDerivativesOutput<Real>& out)
{
  runPairPass(exec, nv, range, VelocityDerivativesEvaluator<Real, K>{kernel, fields, u, out});
}

} // namespace gcsph::sph
