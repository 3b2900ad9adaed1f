// NeighbourSearch as the time loop uses it: sort, reorder, views; the re-sort test with a
// skin (pairs stay exact while every particle moved less than skin/2, a sort is asked for
// beyond it); warm calls allocate nothing.
#include "common/Backends.hpp"
#include "sph/NeighbourSearch.hpp"
#include "sph/NeighbourSearchTestSupport.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gcsph::sph {
namespace {

using parallel::Backend;
using parallel::DeviceArray;
using parallel::Exec;

class NeighbourSearchTest : public ::testing::TestWithParam<Backend> {};

// Moves every particle by a random displacement of length `step` (then wraps).
template <class Real>
std::vector<Vec3<Real>> jiggle(const std::vector<Vec3<Real>>& x, const PeriodicBox<Real>& box, double step,
                               unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  std::vector<Vec3<Real>> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    Vec3d d{n(rng), n(rng), n(rng)};
    d = d * (step / norm(d));
    y[i] = box.wrap(x[i] + d.cast<Real>());
  }
  return y;
}

template <class Real>
void skinKeepsPairsExact(Backend backend, int reach)
{
  SCOPED_TRACE(std::to_string(reach) + " cells per support radius");
  const Exec exec{backend};
  // Periodic x and y (wrapping across the faces between sorts), open z with particles
  // kept well inside.
  const auto box64 = test::makeBox({0, 0, 0}, {1, 0.8, 0.6}, true, true, false);
  const auto box = test::castBox<Real>(box64);
  const Real radius = Real(0.1);
  NeighbourSearch<Real> search(exec, box, radius, Real(0.2), reach);
  const Real skin = search.grid().skin();
  ASSERT_GE(skin, Real(0.02) * Real(0.999));

  auto start = test::randomIn(box64, 3000, 31);
  for (auto& p : start) p.z = 0.1 + 0.4 * (p.z / 0.6);
  DeviceArray<Vec3<Real>> x(backend, test::castPositions<Real>(start));
  EXPECT_TRUE(search.needsResort(x.cview())) << "never sorted";
  EXPECT_EQ(search.maxDisplacementSinceSort(x.cview()), std::numeric_limits<Real>::infinity());
  auto sorted = test::sortAndReorder(search, x);
  EXPECT_FALSE(search.needsResort(sorted.cview())) << "nothing moved";
  EXPECT_EQ(search.maxDisplacementSinceSort(sorted.cview()), Real(0));

  // Three steps, each moving every particle by skin/8: 3/8 of the skin in total < 1/2.
  auto host = sorted.toHost();
  const auto reference = host;
  for (int step = 0; step < 3; ++step) {
    host = jiggle(host, box, double(skin) / 8, 40 + step);
    DeviceArray<Vec3<Real>> moved(backend, host);
    ASSERT_FALSE(search.needsResort(moved.cview())) << "step " << step;
    search.buildCsr(moved.cview());
    SCOPED_TRACE("step " + std::to_string(step));
    const auto expected = test::bruteForce(box, host, radius);
    test::expectSamePairs<Real>(test::collect<Real>(exec, search.csr(moved.cview()), moved.size()), expected, 0.1,
                                test::cutoffTolerance<Real>(backend));
    test::expectSamePairs<Real>(test::collect<Real>(exec, search.cellWalk(moved.cview()), moved.size()), expected,
                                0.1, test::cutoffTolerance<Real>(backend));
  }
  // One particle moves a little more than half the skin (net, from its sort position):
  // now a sort is needed.
  auto far = reference;
  far[1234] = box.wrap(reference[1234] + Vec3<Real>{skin * Real(0.51), 0, 0});
  DeviceArray<Vec3<Real>> farD(backend, far);
  EXPECT_TRUE(search.needsResort(farD.cview()));
  // A NaN asks for a sort too (which then reports it), wherever it falls in the reduction
  // and with nothing else moved far.
  for (const std::size_t at : {std::size_t(0), std::size_t(7), reference.size() - 1}) {
    auto nan = reference;
    nan[at].x = std::numeric_limits<Real>::quiet_NaN();
    DeviceArray<Vec3<Real>> nanD(backend, nan);
    EXPECT_TRUE(search.needsResort(nanD.cview())) << "NaN at particle " << at;
    EXPECT_EQ(search.maxDisplacementSinceSort(nanD.cview()), std::numeric_limits<Real>::infinity());
  }
  // A different particle count too.
  DeviceArray<Vec3<Real>> fewer(backend, std::vector<Vec3<Real>>(reference.begin(), reference.begin() + 10));
  EXPECT_TRUE(search.needsResort(fewer.cview()));
}

TEST_P(NeighbourSearchTest, SkinKeepsPairsExactFloat)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  for (int reach = 1; reach <= 3; ++reach) skinKeepsPairsExact<float>(GetParam(), reach);
}

TEST_P(NeighbourSearchTest, SkinKeepsPairsExactDouble)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  for (int reach = 1; reach <= 3; ++reach) skinKeepsPairsExact<double>(GetParam(), reach);
}

TEST_P(NeighbourSearchTest, WithoutSkinAnyMotionAsksForASort)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  const auto box = test::makeBox({0, 0, 0}, {1, 1, 1}, false, false, false);
  NeighbourSearch<double> search(exec, box, 0.1);
  EXPECT_DOUBLE_EQ(search.grid().skin(), 0.0);
  DeviceArray<Vec3d> x(GetParam(), test::randomIn(box, 100, 5));
  auto sorted = test::sortAndReorder(search, x);
  EXPECT_FALSE(search.needsResort(sorted.cview()));
  auto host = sorted.toHost();
  host[50].y += 1e-9;
  DeviceArray<Vec3d> moved(GetParam(), host);
  EXPECT_TRUE(search.needsResort(moved.cview()));
}

TEST_P(NeighbourSearchTest, WarmStepsAllocateNothing)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  const auto box = test::makeBox({0, 0, 0}, {1, 1, 1}, true, true, true);
  NeighbourSearch<float> search(exec, test::castBox<float>(box), 0.08f);
  DeviceArray<Vec3f> x(GetParam(), test::castPositions<float>(test::randomIn(box, 5000, 8)));
  DeviceArray<Vec3f> sorted(GetParam(), x.size());
  auto step = [&] {
    const auto perm = search.sort(x.cview());
    parallel::gather(exec, x.cview(), perm, sorted.view());
    x.assign(sorted);
    search.buildCsr(x.cview());
    return search.needsResort(x.cview());
  };
  EXPECT_FALSE(step());
  const long allocations = search.workspace().allocationCount();
  const Index* perm = search.permutation().data();
  const Index* indices = search.csrList().indices().data();
  for (int k = 0; k < 3; ++k) EXPECT_FALSE(step());
  EXPECT_EQ(search.workspace().allocationCount(), allocations);
  EXPECT_EQ(search.permutation().data(), perm);
  EXPECT_EQ(search.csrList().indices().data(), indices);
  // Sorting a sorted set is the identity.
  std::vector<Index> h(static_cast<std::size_t>(search.permutation().size()));
  parallel::copyBytes(Backend::cpu, h.data(), GetParam(), search.permutation().data(), h.size() * sizeof(Index));
  for (std::size_t k = 0; k < h.size(); ++k) ASSERT_EQ(h[k], Index(k));
}

TEST_P(NeighbourSearchTest, ViewsRejectAWrongParticleCount)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  const auto box = test::makeBox({0, 0, 0}, {1, 1, 1}, false, false, false);
  NeighbourSearch<double> search(exec, box, 0.1);
  DeviceArray<Vec3d> x(GetParam(), test::randomIn(box, 100, 5));
  auto sorted = test::sortAndReorder(search, x);
  search.buildCsr(sorted.cview());
  DeviceArray<Vec3d> fewer(GetParam(), 50);
  EXPECT_THROW(search.cellWalk(fewer.cview()), std::invalid_argument);
  EXPECT_THROW(search.csr(fewer.cview()), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Backends, NeighbourSearchTest, ::testing::ValuesIn(test::allBackends()),
                         test::backendParamName);

}  // namespace
}  // namespace gcsph::sph
