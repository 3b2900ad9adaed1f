// CSR neighbour list, in both layouts (rows; slices, sliced ELL): same pairs as brute force
// on every scenario, indices ascending per particle, in the cell walk's order, offsets
// (and the slices' padded sizes) consistent, CUDA identical to the CPU list, the int32
// overflow check.
#include "common/Backends.hpp"
#include "core/Error.hpp"
#include "sph/CsrNeighbourList.hpp"
#include "sph/NeighbourSearchTestSupport.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <numeric>

namespace gcsph::sph {
namespace {

using parallel::Backend;
using parallel::DeviceArray;
using parallel::Exec;

class CsrList : public ::testing::TestWithParam<Backend> {};

template <class Real>
std::vector<Index> toHost(parallel::Span<const Index> s, Backend space)
{
  std::vector<Index> h(static_cast<std::size_t>(s.size()));
  parallel::copyBytes(Backend::cpu, h.data(), space, s.data(), h.size() * sizeof(Index));
  return h;
}

template <class Real>
void csrMatchesBruteForce(Backend backend, NeighbourListLayout layout)
{
  const Exec exec{backend};
  for (int reach = 1; reach <= CellGrid<Real>::maxReach; ++reach)
  for (const auto& sc : test::scenarios()) {
    SCOPED_TRACE(sc.name + ", " + std::to_string(reach) + " cells per support radius, " +
                 (layout == NeighbourListLayout::rows ? "rows" : "slices"));
    const auto box = test::castBox<Real>(sc.box);
    const Real radius = static_cast<Real>(sc.radius);
    NeighbourSearch<Real> search(exec, box, radius, Real(0), reach, layout);
    DeviceArray<Vec3<Real>> x(backend, test::castPositions<Real>(sc.positions));
    const auto sorted = test::sortAndReorder(search, x);
    const auto& list = search.buildCsr(sorted.cview());
    ASSERT_EQ(list.layout(), layout);
    const auto view = search.csr(sorted.cview());
    const auto got = test::collect<Real>(exec, view, sorted.size());
    const auto hostSorted = sorted.toHost();
    test::expectAscendingPerParticle(got);
    test::expectSamePairs<Real>(got, test::bruteForce(box, hostSorted, radius), sc.radius,
                                test::cutoffTolerance<Real>(backend));
    EXPECT_EQ(static_cast<std::size_t>(list.pairCount()), got.size());

    const auto offsets = toHost<Real>(list.offsets(), backend);
    const std::vector<Index> counts = list.neighbourCounts();
    ASSERT_EQ(static_cast<Index>(counts.size()), sorted.size());
    EXPECT_EQ(std::accumulate(counts.begin(), counts.end(), std::int64_t(0)), std::int64_t(list.pairCount()));
    EXPECT_EQ(offsets.front(), 0);
    for (std::size_t i = 1; i < offsets.size(); ++i) ASSERT_LE(offsets[i - 1], offsets[i]);
    if (layout == NeighbourListLayout::rows) {
      ASSERT_EQ(static_cast<Index>(offsets.size()), sorted.size() + 1);
      EXPECT_EQ(offsets.back(), list.pairCount());
      EXPECT_EQ(list.entryCount(), list.pairCount());
      EXPECT_TRUE(list.counts().empty());
    } else {
      // A slice of 32 particles holds its longest row 32 times over (sliced ELL).
      const Index w = NeighbourRow::sliceWidth;
      const Index slices = (sorted.size() + w - 1) / w;
      ASSERT_EQ(static_cast<Index>(offsets.size()), slices + 1);
      for (Index s = 0; s < slices; ++s) {
        const auto first = counts.begin() + s * w;
        const auto last = counts.begin() + std::min((s + 1) * w, sorted.size());
        ASSERT_EQ(offsets[static_cast<std::size_t>(s + 1)] - offsets[static_cast<std::size_t>(s)],
                  w * *std::max_element(first, last))
            << "slice " << s;
      }
      EXPECT_EQ(offsets.back(), list.entryCount());
      EXPECT_GE(list.entryCount(), list.pairCount());
    }

    // The stored list and the cell walk report the same pairs in the same order.
    const auto walked = test::collect<Real>(exec, search.cellWalk(sorted.cview()), sorted.size());
    ASSERT_EQ(walked.size(), got.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      ASSERT_EQ(walked[k].i, got[k].i);
      ASSERT_EQ(walked[k].j, got[k].j);
    }

    if (backend == Backend::cuda) {
      // Same input on the CPU: same permutation, same neighbours in the same order (pairs
      // at the cut-off within rounding aside, which expectSamePairs tolerates above), and
      // the same layout arrays (the slices' padding, never written, aside).
      NeighbourSearch<Real> cpu(Exec::cpu(), box, radius, Real(0), reach, layout);
      DeviceArray<Vec3<Real>> xc(Backend::cpu, test::castPositions<Real>(sc.positions));
      const auto sortedCpu = test::sortAndReorder(cpu, xc);
      EXPECT_EQ(toHost<Real>(cpu.permutation(), Backend::cpu), toHost<Real>(search.permutation(), backend));
      const auto& cpuList = cpu.buildCsr(sortedCpu.cview());
      if (cpuList.pairCount() == list.pairCount()) {
        EXPECT_EQ(toHost<Real>(cpuList.offsets(), Backend::cpu), offsets);
        EXPECT_EQ(cpuList.neighbourCounts(), counts);
        const auto cpuGot = test::collect<Real>(Exec::cpu(), cpu.csr(sortedCpu.cview()), sortedCpu.size());
        ASSERT_EQ(cpuGot.size(), got.size());
        for (std::size_t k = 0; k < got.size(); ++k) {
          ASSERT_EQ(cpuGot[k].i, got[k].i);
          ASSERT_EQ(cpuGot[k].j, got[k].j);
        }
      }
    }
  }
}

TEST_P(CsrList, MatchesBruteForceFloat)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  for (const auto layout : {NeighbourListLayout::rows, NeighbourListLayout::slices})
    csrMatchesBruteForce<float>(GetParam(), layout);
}

TEST_P(CsrList, MatchesBruteForceDouble)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  for (const auto layout : {NeighbourListLayout::rows, NeighbourListLayout::slices})
    csrMatchesBruteForce<double>(GetParam(), layout);
}

TEST_P(CsrList, RebuildReusesItsArrays)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  const auto sc = test::scenarios()[1];
  for (const auto layout : {NeighbourListLayout::rows, NeighbourListLayout::slices}) {
    NeighbourSearch<double> search(exec, sc.box, sc.radius, 0.0, defaultCellsPerSupport, layout);
    DeviceArray<Vec3d> x(GetParam(), sc.positions);
    const auto sorted = test::sortAndReorder(search, x);
    search.buildCsr(sorted.cview());
    const Index* offsets = search.csrList().offsets().data();
    const Index* indices = search.csrList().indices().data();
    const Index* counts = search.csrList().counts().data();
    const long allocations = search.workspace().allocationCount();
    for (int step = 0; step < 3; ++step) {
      search.sort(sorted.cview());
      search.buildCsr(sorted.cview());
    }
    EXPECT_EQ(search.csrList().offsets().data(), offsets);
    EXPECT_EQ(search.csrList().indices().data(), indices);
    EXPECT_EQ(search.csrList().counts().data(), counts);
    EXPECT_EQ(search.workspace().allocationCount(), allocations) << "a warm build must not allocate";
  }
}

TEST(CsrListOverflow, MoreThanInt32PairsIsAnError)
{
  const std::int64_t max = std::numeric_limits<Index>::max();
  EXPECT_EQ(CsrNeighbourList<float>::checkedPairCount(max, 10), Index(max));
  EXPECT_EQ(CsrNeighbourList<double>::checkedPairCount(0, 0), 0);
  EXPECT_THROW(CsrNeighbourList<double>::checkedPairCount(max + 1, 10), core::Error);
  try {
    CsrNeighbourList<double>::checkedPairCount(std::int64_t(5) << 31, 123);
    ADD_FAILURE() << "expected an Error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("10737418240 neighbour pairs for 123 particles"), std::string::npos)
        << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, CsrList, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

}  // namespace
}  // namespace gcsph::sph
