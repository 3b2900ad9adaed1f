// Whole mirror images at a symmetry plane (sph/MirroredNeighbourView.hpp), on every
// back-end: the fluid passes over the mirrored view of a half domain (fluid above the plane
// z = 0, a layer of symmetry particles on it and an explicit wall image beyond it, both of
// which the view must leave out, and a wall particle on the plane, its own image) give, at every fluid particle, what the same passes give
// over the whole domain built explicitly (the half and its reflection z -> -z, vectors
// reflected): B and Bhat (10)-(11), grad^c u and lap^c u (12)-(13) with u's z-component odd
// in z, grad^c p and L1 of (14) with p even, and L2 of (14) with a's z-component odd. A
// corner of two planes (x = 0 too) is checked the same way. A kernel source: the passes run
// on the back-end.
#include "common/Backends.hpp"
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"
#include "sph/ContinuityRate.hpp"
#include "sph/CorrectionTensors.hpp"
#include "sph/MirroredNeighbourView.hpp"
#include "sph/NeighbourSearch.hpp"
#include "sph/PressureGradient.hpp"
#include "sph/QuinticKernel.hpp"
#include "sph/VelocityDerivatives.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace gcsph;
using particles::ParticleKind;

namespace {

class MirroredNeighbourView : public ::testing::TestWithParam<parallel::Backend> {
protected:
  void SetUp() override { GCSPH_SKIP_IF_UNAVAILABLE(GetParam()); }
};

constexpr double d = 0.1, R = 0.3;

struct Particles {
  std::vector<Vec3d> x, u, a;
  std::vector<ParticleKind> kind;
  std::vector<double> p, v;
};

// The fields: u and a with components even in x and z except the reflected ones (odd),
// p even; planes is the mask of the mirror axes (bit 0: x = 0, bit 2: z = 0).
void addParticle(Particles& s, const Vec3d& x, ParticleKind k)
{
  s.x.push_back(x);
  s.kind.push_back(k);
  s.u.push_back({x.x * (1 + x.y), std::cos(x.y) + x.z * x.z + x.x * x.x, x.z * (1 + x.y)});
  s.a.push_back({3 * x.x, 1 + x.x * x.x + x.z * x.z, 2 * x.z * (1 - x.y)});
  s.p.push_back(1 + x.y + x.z * x.z + 0.5 * x.x * x.x);
  s.v.push_back(d * d * d * (1 + 0.1 * std::cos(7 * (x.x * x.x + x.z * x.z + x.y))));
}

struct Results {
  std::vector<sph::SymTensor3<double>> b, bhat;
  std::vector<sph::Mat3<double>> gradU;
  std::vector<Vec3d> lapU, gradP;
  std::vector<double> l1, drhodt;
};

// The passes over the particles of s (sorted by cell as the solver's store is), with the
// view mirrored in `planes` (count 0: plain); the results in the order of s.
Results passes(const parallel::Exec& exec, const Particles& s, const sph::PeriodicBox<double>& box,
               sph::MirrorPlanes<double> planes)
{
  const Index n = static_cast<Index>(s.x.size());
  sph::NeighbourSearch<double> search(exec, box, R);
  parallel::DeviceArray<Vec3d> x0(exec.backend, s.x), x(exec.backend, n), u0(exec.backend, s.u), u(exec.backend, n),
      a0(exec.backend, s.a), a(exec.backend, n);
  parallel::DeviceArray<ParticleKind> k0(exec.backend, s.kind), k(exec.backend, n);
  parallel::DeviceArray<double> p0(exec.backend, s.p), p(exec.backend, n), v0(exec.backend, s.v), v(exec.backend, n);
  const auto perm = search.sort(x0.cview());
  parallel::gather(exec, x0.cview(), perm, x.view());
  parallel::gather(exec, u0.cview(), perm, u.view());
  parallel::gather(exec, a0.cview(), perm, a.view());
  parallel::gather(exec, k0.cview(), perm, k.view());
  parallel::gather(exec, p0.cview(), perm, p.view());
  parallel::gather(exec, v0.cview(), perm, v.view());
  search.buildCsr(x.cview());
  planes.positions = x.cview();
  const sph::MirroredNeighbourView<double, sph::CsrNeighbourView<double>> nv{search.csr(x.cview()), k.cview(), planes,
                                                                             R, 1e-3 * d};
  const sph::QuinticKernel<double> kernel(R / sph::QuinticKernel<double>::kappa);
  const sph::ParticleRange all = sph::ParticleRange::all(n);
  parallel::DeviceArray<sph::SymTensor3<double>> b(exec.backend, n), bhat(exec.backend, n);
  parallel::DeviceArray<std::int32_t> flags(exec.backend, n);
  sph::runCorrectionTensors<double>(exec, kernel, nv, v.cview(), all, {b.view(), bhat.view(), flags.view()});
  const sph::OperatorFields<double> fields{v.cview(), b.cview(), bhat.cview()};
  parallel::DeviceArray<sph::Mat3<double>> gradU(exec.backend, n);
  parallel::DeviceArray<Vec3d> lapU(exec.backend, n), gradP(exec.backend, n), accel(exec.backend, n);
  parallel::DeviceArray<double> l1(exec.backend, n), drhodt(exec.backend, n);
  sph::velocityDerivatives<double>(exec, kernel, nv, fields, u.cview(), all, {gradU.view(), lapU.view()});
  parallel::DeviceArray<double> rho(exec.backend, std::vector<double>(std::size_t(n), 1000.0));
  sph::pressureGradient<double>(exec, kernel, nv, fields, {k.cview(), rho.cview(), p.cview(), true}, all,
                                {gradP.view(), accel.view(), l1.view()});
  // L2 reads the given a (not the pass's): a field whose reflection is known.
  sph::continuityRate<double>(exec, kernel, nv, fields,
                              {k.cview(), rho.cview(), gradU.cview(), a.cview(), l1.cview(), 1.0, 1e-3}, all,
                              drhodt.view());
  std::vector<Index> order(static_cast<std::size_t>(n));
  parallel::copyBytes(parallel::Backend::cpu, order.data(), exec.backend, perm.data(), order.size() * sizeof(Index));
  // Sorted slot q holds particle order[q]: back to the order of s.
  const auto unsorted = [&](const auto& array) {
    const auto sorted = array.toHost();
    auto out = sorted;
    for (std::size_t q = 0; q < sorted.size(); ++q) out[std::size_t(order[q])] = sorted[q];
    return out;
  };
  return Results{unsorted(b), unsorted(bhat), unsorted(gradU), unsorted(lapU), unsorted(gradP), unsorted(l1),
                 unsorted(drhodt)};
}

double relDiff(double x, double y) { return std::abs(x - y) / std::max(1.0, std::abs(y)); }

// Mirrors in z = 0 (and x = 0 with corner): the half against the whole, fluid particle by
// fluid particle.
void expectTheWholeDomain(const parallel::Exec& exec, bool corner)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2 * d, 0.2 * d);
  Particles half, whole;
  const int nx = 8, ny = 6, nz = 5;
  std::vector<Vec3d> fluid;
  for (int kz = 0; kz < nz; ++kz)
    for (int ky = 0; ky < ny; ++ky)
      for (int kx = 0; kx < nx; ++kx)
        fluid.push_back({(kx + 0.5) * d + jitter(rng), (ky + 0.5) * d + jitter(rng), (kz + 0.5) * d + jitter(rng)});
  for (const Vec3d& x : fluid) addParticle(half, x, ParticleKind::fluid);
  const std::size_t nHalf = half.x.size();
  // What the view must leave out: the symmetry layer on the plane, a wall image beyond it.
  for (int ky = 0; ky < ny; ++ky)
    for (int kx = 0; kx < nx; ++kx) addParticle(half, {(kx + 0.5) * d, (ky + 0.5) * d, 0}, ParticleKind::symmetry);
  addParticle(half, {0.35, 0.25, -0.05}, ParticleKind::wall);
  // A wall particle ON the plane (a wall's edge row) is its own image: once in the whole.
  addParticle(half, {0.45, 0.35, 0}, ParticleKind::wall);
  // The whole: the fluid and its reflections (z, and x with the corner).
  for (const Vec3d& x : fluid)
    for (int sx : {1, -1})
      for (int sz : {1, -1}) {
        if (sx < 0 && !corner) continue;
        addParticle(whole, {sx * x.x, x.y, sz * x.z}, ParticleKind::fluid);
      }
  addParticle(whole, {0.45, 0.35, 0}, ParticleKind::wall);
  sph::PeriodicBox<double> halfBox, wholeBox;
  halfBox.lower = {0, 0, 0};
  halfBox.length = {nx * d, ny * d, nz * d};
  halfBox.periodic[0] = !corner; // without the corner: x and y periodic
  halfBox.periodic[1] = true;
  wholeBox = halfBox;
  wholeBox.lower.z = -nz * d;
  wholeBox.length.z = 2 * nz * d;
  if (corner) {
    wholeBox.lower.x = -nx * d;
    wholeBox.length.x = 2 * nx * d;
  }
  sph::MirrorPlanes<double> planes;
  planes.count = corner ? 2 : 1;
  planes.axis[0] = 2;
  planes.coordinate[0] = 0;
  planes.side[0] = 1;
  planes.axis[1] = 0;
  planes.coordinate[1] = 0;
  planes.side[1] = 1;
  const Results h = passes(exec, half, halfBox, planes);
  const Results w = passes(exec, whole, wholeBox, sph::MirrorPlanes<double>{});
  double worst = 0;
  int nearPlane = 0;
  for (std::size_t i = 0; i < nHalf; ++i) {
    // whole's particle of the same position: the (+x, +z) copy, index 4i (corner) or 2i.
    const std::size_t j = corner ? 4 * i : 2 * i;
    ASSERT_EQ(whole.x[j], half.x[i]);
    nearPlane += half.x[i].z < R ? 1 : 0;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, relDiff(h.b[i](r, c), w.b[j](r, c)));
        worst = std::max(worst, relDiff(h.bhat[i](r, c), w.bhat[j](r, c)));
        worst = std::max(worst, relDiff(h.gradU[i](r, c), w.gradU[j](r, c)));
      }
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, relDiff(h.lapU[i][c], w.lapU[j][c]));
      worst = std::max(worst, relDiff(h.gradP[i][c], w.gradP[j][c]));
    }
    worst = std::max(worst, relDiff(h.l1[i], w.l1[j]));
    worst = std::max(worst, relDiff(h.drhodt[i], w.drhodt[j]));
  }
  EXPECT_GT(nearPlane, 100);
  EXPECT_LT(worst, 1e-9) << (corner ? "corner" : "plane");
}

} // namespace

TEST_P(MirroredNeighbourView, TheHalfDomainsPassesAreTheWholeDomainsAtAPlane)
{
  expectTheWholeDomain(parallel::Exec{GetParam()}, false);
}

TEST_P(MirroredNeighbourView, TheHalfDomainsPassesAreTheWholeDomainsAtACornerOfTwoPlanes)
{
  expectTheWholeDomain(parallel::Exec{GetParam()}, true);
}

INSTANTIATE_TEST_SUITE_P(Backends, MirroredNeighbourView, ::testing::ValuesIn(test::allBackends()),
                         test::backendParamName);
