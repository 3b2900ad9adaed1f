// Convergence of the corrected gradient and Laplacian for f = sin(ax) sin(by) sin(cz) on
// disordered lattices (20 % of delta0) at h, h/2, h/4 (h = delta0). The lattice and its
// displacement pattern are the same at every level, scaled about a fixed point x0, and the
// error is the RMS over the 27 central particles, so the levels differ only by h.
// Expected orders on a disordered lattice: 1 for the gradient (exact for linear fields;
// the error is B T : H / 2 with T = O(h)) and 1 for the Laplacian (exact for quadratic
// fields; the cubic term leaves O(h)). Asserted: >= 0.8 of each.
#include "common/Backends.hpp"
#include "sph/common/OperatorRun.hpp"
#include "sph/common/ParticleSets.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace gcsph::test {
namespace {

class Convergence : public ::testing::TestWithParam<parallel::Backend> {};

struct TrigField {
  double a = 1.1, b = 0.9, c = 1.3;
  double value(const Vec3d& x) const { return std::sin(a * x.x) * std::sin(b * x.y) * std::sin(c * x.z); }
  Vec3d gradient(const Vec3d& x) const
  {
    const double sx = std::sin(a * x.x), sy = std::sin(b * x.y), sz = std::sin(c * x.z);
    return Vec3d{a * std::cos(a * x.x) * sy * sz, b * sx * std::cos(b * x.y) * sz, c * sx * sy * std::cos(c * x.z)};
  }
  double laplacian(const Vec3d& x) const { return -(a * a + b * b + c * c) * value(x); }
};

TEST_P(Convergence, GradientAndLaplacianOrders)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const TrigField field;
  const Vec3d x0{0.3, 0.2, 0.1};
  double errGrad[3], errLap[3];
  for (int level = 0; level < 3; ++level) {
    LatticeSpec spec;
    spec.delta0 = 0.2 / (1 << level);
    spec.disorder = 0.2;
    spec.seed = 42;
    spec.origin = x0;
    const ParticleSet set = makeLattice("convergence", spec);
    FieldInput in;
    for (const Vec3d& x : set.positions) {
      in.f.push_back(field.value(x));
      in.u.push_back(Vec3d{});
    }
    const OperatorResults<double> r = runOperators<double>(set, GetParam(), in, spec.delta0);
    double sg = 0, sl = 0;
    for (Index i = 0; i < set.probeCount; ++i) {
      sg += norm2(r.grad[i] - field.gradient(set.positions[i]));
      const double dl = r.lap[i] - field.laplacian(set.positions[i]);
      sl += dl * dl;
    }
    errGrad[level] = std::sqrt(sg / set.probeCount);
    errLap[level] = std::sqrt(sl / set.probeCount);
    std::printf("[%s] h = %.4f  gradient RMS error %.3e  Laplacian RMS error %.3e\n",
                std::string(parallel::backendName(GetParam())).c_str(), spec.delta0, errGrad[level], errLap[level]);
  }
  for (int level = 0; level < 2; ++level) {
    const double pGrad = std::log2(errGrad[level] / errGrad[level + 1]);
    const double pLap = std::log2(errLap[level] / errLap[level + 1]);
    std::printf("  order h/%d -> h/%d: gradient %.2f  Laplacian %.2f\n", 1 << level, 2 << level, pGrad, pLap);
    EXPECT_GE(pGrad, 0.8 * 1.0);
    EXPECT_GE(pLap, 0.8 * 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, Convergence, ::testing::ValuesIn(allBackends()), backendParamName);

}  // namespace
}  // namespace gcsph::test
