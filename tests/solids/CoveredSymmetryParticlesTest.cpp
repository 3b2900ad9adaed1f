// CoveredSymmetryParticles.hpp on every back-end (the CUDA case runs the same input and is
// compared with the CPU's result; it skips without a device). A square prism of side 2
// spans the slab 0 < z < 1 with its end on the symmetry plane z = 1: surface particles on
// its four sides only (none on the end, as solids/SymmetryPlaneFaces.hpp leaves it), and a
// symmetry layer at z = 1 and 1.5 with x, y on a 0.5 lattice. Covered: exactly the layer
// particles inside the square within the support of a side particle; those beside the
// square, at its corners, on its faces' extensions and (with a short support) deep inside
// it are not. A covered particle takes its nearest side particle's p and rho and that
// particle's velocity less its component along the plane's normal; the others keep
// theirs; every particle that is not symmetry is 0 in the mask.
#include "common/Backends.hpp"
#include "parallel/DeviceArray.hpp"
#include "particles/ParticleStore.hpp"
#include "sph/NeighbourSearch.hpp"
#include "solids/CoveredSymmetryParticles.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <vector>

using namespace gcsph;
using particles::ParticleKind;

namespace {

class CoveredSymmetryParticlesTest : public ::testing::TestWithParam<parallel::Backend> {
protected:
  void SetUp() override { GCSPH_SKIP_IF_UNAVAILABLE(GetParam()); }
};

struct Result {
  std::vector<Vec3d> position, velocity;
  std::vector<ParticleKind> kind;
  std::vector<double> p, rho;
  std::vector<std::int32_t> covered;
};

// The prism's sides sampled at 0.25 x 0.25 patches (centres 0.125 from the edges), the
// layer, and one fluid particle; mass tags the particles' original order.
particles::ParticleStore<double> prismAndLayer()
{
  std::vector<Vec3d> x, n;
  std::vector<ParticleKind> k;
  for (int side = 0; side < 4; ++side)
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 4; ++b) {
        const double t = -1 + 0.125 + 0.25 * a, z = 0.125 + 0.25 * b;
        const Vec3d xs = side == 0 ? Vec3d{1, t, z} : side == 1 ? Vec3d{-1, t, z} : side == 2 ? Vec3d{t, 1, z} : Vec3d{t, -1, z};
        const Vec3d ns = side == 0 ? Vec3d{1, 0, 0} : side == 1 ? Vec3d{-1, 0, 0} : side == 2 ? Vec3d{0, 1, 0} : Vec3d{0, -1, 0};
        x.push_back(xs);
        n.push_back(ns);
        k.push_back(ParticleKind::solidSurface);
      }
  for (const double z : {1.0, 1.5})
    for (int a = -4; a <= 4; ++a)
      for (int b = -4; b <= 4; ++b) {
        x.push_back(Vec3d{0.5 * a, 0.5 * b, z});
        n.push_back(Vec3d{0, 0, -1});
        k.push_back(ParticleKind::symmetry);
      }
  x.push_back(Vec3d{1.6, 0.3, 0.5}); // a fluid particle beside the prism
  n.push_back(Vec3d{});
  k.push_back(ParticleKind::fluid);
  // Probes off the lattice: just outside a corner, just outside a face, just inside a face.
  for (const Vec3d& probe : {Vec3d{1.05, 1.05, 1}, Vec3d{1.02, 0.3, 1}, Vec3d{0.97, -0.6, 1}}) {
    x.push_back(probe);
    n.push_back(Vec3d{0, 0, -1});
    k.push_back(ParticleKind::symmetry);
  }
  const Index count = static_cast<Index>(x.size());
  particles::ParticleStore<double> s(parallel::Backend::cpu, count);
  auto v = s.view();
  for (Index i = 0; i < count; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    v.position[i] = x[u];
    v.normal[i] = n[u];
    v.kind[i] = k[u];
    v.mass[i] = static_cast<double>(i);
    v.p[i] = 10.0 + i;
    v.rho[i] = 1000.0 + 0.5 * i;
    v.velocity[i] = Vec3d{0.1 * i, -0.2, 0.3 + 0.01 * i};
    v.area[i] = 0.0625;
    v.bodyId[i] = k[u] == ParticleKind::solidSurface ? 0 : -1;
  }
  return s;
}

Result mark(parallel::Backend backend, double support)
{
  const parallel::Exec exec{backend};
  particles::ParticleStore<double> s(prismAndLayer(), backend);
  sph::PeriodicBox<double> box;
  box.lower = Vec3d{-4, -4, -4};
  box.length = Vec3d{8, 8, 8};
  sph::NeighbourSearch<double> search(exec, box, support);
  s.reorder(exec, search.sort(s.position().cview()));
  search.buildCsr(s.position().cview());
  const auto nv = search.csr(s.position().cview());
  parallel::DeviceArray<std::int32_t> covered(backend, s.size());
  auto v = s.view();
  solids::markCoveredSymmetryParticles<double>(exec, nv, solids::CoveredSymmetryInputs<double>{v.kind, v.normal},
                                               solids::CoveredSymmetryOutputs<double>{covered.view(), v.p, v.rho, v.velocity});
  // Back in the original order (mass is the tag).
  const particles::ParticleStore<double> h(s, parallel::Backend::cpu);
  const auto c = h.cview();
  const std::vector<std::int32_t> cov = covered.toHost();
  Result r;
  const std::size_t n = static_cast<std::size_t>(h.size());
  r.position.resize(n);
  r.velocity.resize(n);
  r.kind.resize(n);
  r.p.resize(n);
  r.rho.resize(n);
  r.covered.resize(n);
  for (Index i = 0; i < h.size(); ++i) {
    const std::size_t t = static_cast<std::size_t>(c.mass[i]);
    r.position[t] = c.position[i];
    r.velocity[t] = c.velocity[i];
    r.kind[t] = c.kind[i];
    r.p[t] = c.p[i];
    r.rho[t] = c.rho[i];
    r.covered[t] = cov[static_cast<std::size_t>(i)];
  }
  return r;
}

bool insideSquare(const Vec3d& x)
{
  return std::abs(x.x) < 1 && std::abs(x.y) < 1;
}

void expectExpected(const Result& r, double support)
{
  const particles::ParticleStore<double> original = prismAndLayer();
  const auto o = original.cview();
  int covered = 0;
  for (std::size_t i = 0; i < r.kind.size(); ++i) {
    const Index ii = static_cast<Index>(i);
    if (r.kind[i] != ParticleKind::symmetry) {
      EXPECT_EQ(r.covered[i], 0) << "particle " << i << " is not a symmetry particle";
      EXPECT_EQ(r.p[i], o.p[ii]);
      continue;
    }
    // Its nearest side particles (brute force; several at equal distance on this lattice)
    // and whether they are within the support.
    double bestD = INFINITY;
    for (std::size_t j = 0; j < r.kind.size(); ++j)
      if (r.kind[j] == ParticleKind::solidSurface)
        bestD = std::min(bestD, norm(r.position[i] - r.position[j]));
    const bool expect = insideSquare(r.position[i]) && bestD < support;
    EXPECT_EQ(r.covered[i], expect ? 1 : 0) << "symmetry particle at (" << r.position[i].x << ", " << r.position[i].y
                                            << ", " << r.position[i].z << ")";
    if (expect) {
      ++covered;
      bool fromANearest = false; // p, rho and the tangential velocity all of one nearest side particle
      for (std::size_t j = 0; j < r.kind.size(); ++j) {
        const Index b = static_cast<Index>(j);
        if (r.kind[j] == ParticleKind::solidSurface && norm(r.position[i] - r.position[j]) < bestD + 1e-12 &&
            r.p[i] == o.p[b] && r.rho[i] == o.rho[b] && r.velocity[i] == (Vec3d{o.velocity[b].x, o.velocity[b].y, 0}))
          fromANearest = true;
      }
      EXPECT_TRUE(fromANearest) << "covered particle " << i << " took p " << r.p[i]
                                << ", not the values of a nearest side particle";
    } else {
      EXPECT_EQ(r.p[i], o.p[ii]);
      EXPECT_EQ(r.rho[i], o.rho[ii]);
      EXPECT_EQ(r.velocity[i], o.velocity[ii]);
    }
  }
  EXPECT_GT(covered, 0);
}

TEST_P(CoveredSymmetryParticlesTest, ExactlyTheLayerParticlesInsideTheSectionAreCoveredAndTakeTheSurfacesValues)
{
  for (const double support : {1.5, 0.7}) {
    SCOPED_TRACE("support " + std::to_string(support));
    const Result r = mark(GetParam(), support);
    expectExpected(r, support);
    // The centre (0, 0, 1) is 1 from every side: covered with the long support only.
    const std::size_t centre = 4 * 32 + 4 * 9 + 4;
    ASSERT_EQ(r.position[centre], (Vec3d{0, 0, 1}));
    EXPECT_EQ(r.covered[centre], support > 1.01 ? 1 : 0);
    if (GetParam() == parallel::Backend::cuda) { // the same input on the CPU
      const Result c = mark(parallel::Backend::cpu, support);
      EXPECT_EQ(r.covered, c.covered);
      EXPECT_EQ(r.p, c.p);
      EXPECT_EQ(r.rho, c.rho);
      EXPECT_EQ(r.velocity, c.velocity);
    }
  }
}

TEST_P(CoveredSymmetryParticlesTest, ArraysOfTheWrongSizeAreRefused)
{
  const parallel::Exec exec{GetParam()};
  particles::ParticleStore<double> s(prismAndLayer(), GetParam());
  sph::PeriodicBox<double> box;
  box.lower = Vec3d{-4, -4, -4};
  box.length = Vec3d{8, 8, 8};
  sph::NeighbourSearch<double> search(exec, box, 1.5);
  s.reorder(exec, search.sort(s.position().cview()));
  search.buildCsr(s.position().cview());
  parallel::DeviceArray<std::int32_t> shortMask(GetParam(), s.size() - 1);
  auto v = s.view();
  EXPECT_THROW(solids::markCoveredSymmetryParticles<double>(
                   exec, search.csr(s.position().cview()), solids::CoveredSymmetryInputs<double>{v.kind, v.normal},
                   solids::CoveredSymmetryOutputs<double>{shortMask.view(), v.p, v.rho, v.velocity}),
               std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Backends, CoveredSymmetryParticlesTest, ::testing::ValuesIn(test::allBackends()),
                         test::backendParamName);

} // namespace
