#pragma once
// smallSolve<N>: solves the dense N x N system A x = b in place (x returned in b) by LU
// (Gaussian elimination) with partial pivoting, for the per-particle 6x6 system of (11).
// Written for registers: every loop has a compile-time trip count and row exchanges are
// compare-and-swap of fixed rows (after step k the largest |A_rk|, r >= k, sits in row k),
// so nvcc never indexes a local array with a run-time value (no local-memory spills).
// Returns min |pivot| / max |A_ij| (0 for a singular matrix): the caller's reciprocal
// condition estimate. A is destroyed.
#include "parallel/Macros.hpp"
#include "sph/Unroll.hpp"

#include <cmath>

namespace gcsph::sph {

template <int N, class Real>
GCSPH_HD GCSPH_FORCEINLINE Real smallSolve(Real (&a)[N][N], Real (&b)[N])
{
  Real scale = Real(0);
  GCSPH_UNROLL
  for (int r = 0; r < N; ++r) {
    GCSPH_UNROLL
    for (int c = 0; c < N; ++c) scale = std::fabs(a[r][c]) > scale ? std::fabs(a[r][c]) : scale;
  }
  if (!(scale > Real(0))) return Real(0);

  Real minPivot = scale;
  GCSPH_UNROLL
  for (int k = 0; k < N; ++k) {
    GCSPH_UNROLL
    for (int r = k + 1; r < N; ++r) {
      const bool swap = std::fabs(a[r][k]) > std::fabs(a[k][k]);
      GCSPH_UNROLL
      for (int c = k; c < N; ++c) {
        const Real hi = a[k][c], lo = a[r][c];
        a[k][c] = swap ? lo : hi;
        a[r][c] = swap ? hi : lo;
      }
      const Real hi = b[k], lo = b[r];
      b[k] = swap ? lo : hi;
      b[r] = swap ? hi : lo;
    }
    const Real pivot = a[k][k];
    minPivot = std::fabs(pivot) < minPivot ? std::fabs(pivot) : minPivot;
    if (!(pivot != Real(0))) return Real(0);
    const Real invPivot = Real(1) / pivot;
    GCSPH_UNROLL
    for (int r = k + 1; r < N; ++r) {
      const Real f = a[r][k] * invPivot;
      GCSPH_UNROLL
      for (int c = k + 1; c < N; ++c) a[r][c] -= f * a[k][c];
      b[r] -= f * b[k];
    }
  }
  GCSPH_UNROLL
  for (int k = N - 1; k >= 0; --k) {
    Real x = b[k];
    GCSPH_UNROLL
    for (int c = k + 1; c < N; ++c) x -= a[k][c] * b[c];
    b[k] = x / a[k][k];
  }
  return minPivot / scale;
}

}  // namespace gcsph::sph
