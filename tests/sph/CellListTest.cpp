// Cell grid and cell-linked list: the grid's shape, the 27-cell walk against brute force
// (particles and arbitrary points) on every back-end, and out-of-domain / NaN reporting.
#include "common/Backends.hpp"
#include "core/Error.hpp"
#include "sph/CellGrid.hpp"
#include "sph/CellList.hpp"
#include "sph/DomainCheckError.hpp"
#include "sph/NeighbourSearchTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace gcsph::sph {
namespace {

using parallel::Backend;
using parallel::DeviceArray;
using parallel::Exec;

TEST(CellGrid, PeriodicAxesTileTheLengthExactly)
{
  const auto b = test::makeBox({0, 0, 0}, {1, 0.35, 0.25}, true, true, true);
  const auto g = CellGrid<double>::make(b, 0.1);
  EXPECT_EQ(g.dims[0], 10);
  EXPECT_EQ(g.dims[1], 3);  // floor(0.35 / 0.1)
  EXPECT_EQ(g.dims[2], 2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(g.cellSize[k], 0.1);
    EXPECT_NEAR(g.cellSize[k] * g.dims[k], b.length[k], 1e-14);
    EXPECT_EQ(g.origin[k], b.lower[k]);
  }
  EXPECT_EQ(g.cellCount(), 60);
}

TEST(CellGrid, OpenAxesHaveAOneCellMargin)
{
  const auto b = test::makeBox({-1, 0, 0}, {1, 0.35, 0}, false, false, false);
  const auto g = CellGrid<double>::make(b, 0.1, 0.5);  // cells 0.15 wide
  EXPECT_EQ(g.dims[0], 7 + 2);                          // ceil(1 / 0.15) + 2
  EXPECT_EQ(g.dims[1], 3 + 2);
  EXPECT_EQ(g.dims[2], 0 + 2);  // a flat set still bins (and walks) correctly
  EXPECT_DOUBLE_EQ(g.origin[0], -1.15);
  EXPECT_DOUBLE_EQ(g.cellSize[0], 0.15);
  EXPECT_NEAR(g.skin(), 0.05, 1e-15);
  // Inside, on the faces and within the margin: binned; beyond it: not.
  EXPECT_NE(g.key(Vec3d{-1, 0, 0}), CellGrid<double>::invalidKey);
  EXPECT_NE(g.key(Vec3d{0, 0.35, 0}), CellGrid<double>::invalidKey);
  EXPECT_NE(g.key(Vec3d{-1.149, 0.49, -0.149}), CellGrid<double>::invalidKey);
  EXPECT_EQ(g.key(Vec3d{-1.151, 0, 0}), CellGrid<double>::invalidKey);
  EXPECT_EQ(g.key(Vec3d{0, 0, 1}), CellGrid<double>::invalidKey);
  EXPECT_EQ(g.key(Vec3d{std::nan(""), 0, 0}), CellGrid<double>::invalidKey);
  EXPECT_EQ(g.key(Vec3d{0, std::numeric_limits<double>::infinity(), 0}), CellGrid<double>::invalidKey);
}

TEST(CellGrid, NeighbourCellsAreUniqueAndAscending)
{
  // A skin of 0.5: cells at least 0.15 wide, so y (0.35) has 2 and z (0.25, >= 2R) has 1.
  const auto b = test::makeBox({0, 0, 0}, {1, 0.35, 0.25}, true, true, true);
  const auto g = CellGrid<float>::make(test::castBox<float>(b), 0.1f, 0.5f);
  ASSERT_EQ(g.dims[1], 2);
  ASSERT_EQ(g.dims[2], 1);
  const int n = g.dims[0];
  ASSERT_GE(n, 3);
  EXPECT_GE(g.cellSize[0], 0.15f);
  int out[3];
  ASSERT_EQ(g.neighbourCells(0, 0, out), 3);
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[1], 1);
  EXPECT_EQ(out[2], n - 1);
  ASSERT_EQ(g.neighbourCells(0, n - 1, out), 3);
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[1], n - 2);
  EXPECT_EQ(out[2], n - 1);
  ASSERT_EQ(g.neighbourCells(0, 4, out), 3);
  EXPECT_EQ(out[0], 3);
  EXPECT_EQ(out[2], 5);
  for (int c = 0; c < 2; ++c) {
    ASSERT_EQ(g.neighbourCells(1, c, out), 2) << "2 periodic cells: each once";
    EXPECT_EQ(out[0], 0);
    EXPECT_EQ(out[1], 1);
  }
  ASSERT_EQ(g.neighbourCells(2, 0, out), 1);
  EXPECT_EQ(out[0], 0);
}

TEST(CellGrid, HalfWidthCellsReachTwoCellsAndKeepTheMargin)
{
  // reach 2: cells of at least R / 2; two of them span R, and the open axes keep a margin
  // of R (two cells) beyond the box, as reach 1's one cell of R.
  const auto b = test::makeBox({-1, 0, 0}, {1, 1, 0.375}, false, true, true);
  const auto g = CellGrid<double>::make(b, 0.1, 0.0, 2);
  EXPECT_EQ(g.reach, 2);
  EXPECT_EQ(g.dims[0], 20 + 4);  // ceil(1 / 0.05) + 2 x 2
  EXPECT_DOUBLE_EQ(g.origin[0], -1.1);
  EXPECT_DOUBLE_EQ(g.cellSize[0], 0.05);
  EXPECT_EQ(g.dims[1], 20);
  EXPECT_EQ(g.dims[2], 7);  // floor(0.375 / 0.05)
  EXPECT_NEAR(g.skin(), 0.0, 1e-15);
  EXPECT_NE(g.key(Vec3d{-1.099, 0.5, 0.1}), CellGrid<double>::invalidKey);
  EXPECT_EQ(g.key(Vec3d{-1.101, 0.5, 0.1}), CellGrid<double>::invalidKey);
  EXPECT_NE(g.key(Vec3d{0.099, 0.5, 0.1}), CellGrid<double>::invalidKey);
  EXPECT_EQ(g.key(Vec3d{0.101, 0.5, 0.1}), CellGrid<double>::invalidKey);
  // The cull margin: half the skin and a rounding allowance, small against a cell.
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(g.cullMargin[k], 0.0);
    EXPECT_LT(g.cullMargin[k], 2e-3 * g.cellSize[k]);
  }
  const auto skinned = CellGrid<double>::make(b, 0.1, 0.2, 2);  // cells of 0.06
  EXPECT_NEAR(skinned.skin(), 0.02, 1e-15);
  EXPECT_NEAR(skinned.cullMargin[0], 0.01 + 6e-5, 1e-6);

  int cell[CellGrid<double>::maxNeighbourCells], offset[CellGrid<double>::maxNeighbourCells];
  // Open x: c - 2 .. c + 2, clipped, with their offsets.
  ASSERT_EQ(g.neighbourCells(0, 0, cell, offset), 3);
  for (int m = 0; m < 3; ++m) {
    EXPECT_EQ(cell[m], m);
    EXPECT_EQ(offset[m], m);
  }
  ASSERT_EQ(g.neighbourCells(0, 10, cell, offset), 5);
  for (int m = 0; m < 5; ++m) {
    EXPECT_EQ(cell[m], 8 + m);
    EXPECT_EQ(offset[m], m - 2);
  }
  ASSERT_EQ(g.neighbourCells(0, 30, cell, offset), 3) << "a probe cell beyond the grid is clamped first";
  {
    EXPECT_EQ(cell[0], 21);
    EXPECT_EQ(offset[0], -2);
    EXPECT_EQ(cell[2], 23);
  }
  // Periodic y (20 cells): wrapped, ascending, offsets telling where each cell lies.
  ASSERT_EQ(g.neighbourCells(1, 0, cell, offset), 5);
  const int at0[5] = {0, 1, 2, 18, 19}, off0[5] = {0, 1, 2, -2, -1};
  for (int m = 0; m < 5; ++m) {
    EXPECT_EQ(cell[m], at0[m]);
    EXPECT_EQ(offset[m], off0[m]);
  }
  ASSERT_EQ(g.neighbourCells(1, 19, cell, offset), 5);
  const int at19[5] = {0, 1, 17, 18, 19}, off19[5] = {1, 2, -2, -1, 0};
  for (int m = 0; m < 5; ++m) {
    EXPECT_EQ(cell[m], at19[m]);
    EXPECT_EQ(offset[m], off19[m]);
  }
  // A periodic axis of fewer than 5 cells: each cell once, no offsets.
  const auto few = CellGrid<double>::make(test::makeBox({0, 0, 0}, {1, 0.2, 1}, false, true, false), 0.1, 0.0, 2);
  ASSERT_EQ(few.dims[1], 4);
  ASSERT_EQ(few.neighbourCells(1, 3, cell, offset), 4);
  for (int m = 0; m < 4; ++m) {
    EXPECT_EQ(cell[m], m);
    EXPECT_EQ(offset[m], CellGrid<double>::offsetUnknown);
  }
  EXPECT_THROW(CellGrid<double>::make(b, 0.1, 0.0, 0), core::Error);
  EXPECT_THROW(CellGrid<double>::make(b, 0.1, 0.0, 4), core::Error);
}

TEST(CellGrid, RejectsBadInput)
{
  const auto b = test::makeBox({0, 0, 0}, {1, 0.05, 1}, false, true, false);
  EXPECT_THROW(CellGrid<double>::make(b, 0.1), core::Error) << "periodic length below R";
  const auto twoImages = test::makeBox({0, 0, 0}, {1, 0.15, 1}, false, true, false);
  EXPECT_THROW(CellGrid<double>::make(twoImages, 0.1), core::Error) << "R <= L < 2R: two images within R";
  EXPECT_NO_THROW(CellGrid<double>::make(test::makeBox({0, 0, 0}, {1, 0.2, 1}, false, true, false), 0.1));
  // L = 2R up to rounding: 0.3 against 2 x (3 x 0.05) = 0.30000000000000004.
  EXPECT_NO_THROW(CellGrid<double>::make(test::makeBox({0, 0, 0}, {1, 0.3, 1}, false, true, false), 3 * 0.05));
  const auto open = test::makeBox({0, 0, 0}, {1, 1, 1}, false, false, false);
  EXPECT_THROW(CellGrid<double>::make(open, 0.0), core::Error);
  EXPECT_THROW(CellGrid<double>::make(open, -1.0), core::Error);
  EXPECT_THROW(CellGrid<double>::make(open, std::nan("")), core::Error);
  EXPECT_THROW(CellGrid<double>::make(open, 0.1, -0.5), core::Error);
  const auto negative = test::makeBox({0, 0, 0}, {1, -1, 1}, false, false, false);
  EXPECT_THROW(CellGrid<double>::make(negative, 0.1), core::Error);
  const auto huge = test::makeBox({0, 0, 0}, {1e4, 1e4, 1e4}, false, false, false);
  EXPECT_THROW(CellGrid<double>::make(huge, 1e-2), core::Error) << "10^18 cells";
}

class CellWalk : public ::testing::TestWithParam<Backend> {};

template <class Real>
void walkMatchesBruteForce(Backend backend)
{
  const Exec exec{backend};
  for (int reach = 1; reach <= CellGrid<Real>::maxReach; ++reach)
  for (const auto& sc : test::scenarios()) {
    SCOPED_TRACE(sc.name + ", " + std::to_string(reach) + " cells per support radius");
    const auto box = test::castBox<Real>(sc.box);
    const Real radius = static_cast<Real>(sc.radius);
    NeighbourSearch<Real> search(exec, box, radius, Real(0), reach);
    DeviceArray<Vec3<Real>> x(backend, test::castPositions<Real>(sc.positions));
    const auto sorted = test::sortAndReorder(search, x);
    const auto view = search.cellWalk(sorted.cview());
    const auto got = test::collect<Real>(exec, view, sorted.size());
    const auto hostSorted = sorted.toHost();
    test::expectAscendingPerParticle(got);
    test::expectSamePairs<Real>(got, test::bruteForce(box, hostSorted, radius), sc.radius,
                                test::cutoffTolerance<Real>(backend));

    // Probe points: random ones, the particles themselves (j = i included now), points on
    // faces and outside the grid, and a NaN point (no neighbours).
    auto points = test::castPositions<Real>(test::randomIn(sc.box, 100, 99));
    for (std::size_t k = 0; k < hostSorted.size() && k < 20; ++k) points.push_back(hostSorted[k]);
    points.push_back(box.lower);
    points.push_back(box.upper());
    points.push_back(box.lower - Vec3<Real>{radius * Real(0.5), radius * Real(0.5), radius * Real(0.5)});
    points.push_back(box.upper() + Vec3<Real>{radius * Real(3), 0, 0});
    points.push_back(Vec3<Real>{std::numeric_limits<Real>::quiet_NaN(), 0, 0});
    const auto gotPoints = test::collectPoints<Real>(exec, view, points);
    test::expectAscendingPerParticle(gotPoints);
    test::expectSamePairs<Real>(gotPoints, test::bruteForcePoints(box, hostSorted, points, radius), sc.radius,
                                test::cutoffTolerance<Real>(backend));
  }
}

TEST_P(CellWalk, MatchesBruteForceFloat)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  walkMatchesBruteForce<float>(GetParam());
}

TEST_P(CellWalk, MatchesBruteForceDouble)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  walkMatchesBruteForce<double>(GetParam());
}

TEST_P(CellWalk, CellRangesPartitionTheSortedParticles)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  const auto sc = test::scenarios()[2];
  for (int reach = 1; reach <= 2; ++reach) {
  SCOPED_TRACE(std::to_string(reach) + " cells per support radius");
  const auto grid = CellGrid<double>::make(sc.box, sc.radius, 0.0, reach);
  CellList<double> list(GetParam(), grid);
  parallel::Workspace ws(GetParam());
  DeviceArray<Vec3d> x(GetParam(), sc.positions);
  list.build(exec, x.cview(), ws);
  std::vector<Index> cellStart(static_cast<std::size_t>(list.cellStart().size()));
  parallel::copyBytes(Backend::cpu, cellStart.data(), GetParam(), list.cellStart().data(),
                      cellStart.size() * sizeof(Index));
  std::vector<std::uint32_t> keys(static_cast<std::size_t>(list.size()));
  parallel::copyBytes(Backend::cpu, keys.data(), GetParam(), list.sortedKeys().data(), keys.size() * 4);
  std::vector<Index> perm(static_cast<std::size_t>(list.size()));
  parallel::copyBytes(Backend::cpu, perm.data(), GetParam(), list.permutation().data(), perm.size() * sizeof(Index));
  ASSERT_EQ(static_cast<Index>(cellStart.size()), grid.cellCount() + 1);
  EXPECT_EQ(cellStart.front(), 0);
  EXPECT_EQ(cellStart.back(), list.size());
  for (Index c = 0; c < grid.cellCount(); ++c) {
    ASSERT_LE(cellStart[c], cellStart[c + 1]);
    for (Index k = cellStart[c]; k < cellStart[c + 1]; ++k) {
      ASSERT_EQ(keys[k], static_cast<std::uint32_t>(c));
      ASSERT_EQ(grid.key(sc.positions[perm[k]]), static_cast<std::uint32_t>(c)) << "particle binned elsewhere";
    }
  }
  }
}

class DomainReport : public ::testing::TestWithParam<Backend> {};

template <class Real>
void expectReport(Backend backend, const std::vector<Vec3<Real>>& x, Index count, Index first)
{
  const Exec exec{backend};
  const auto box = test::castBox<Real>(test::makeBox({0, 0, 0}, {1, 1, 1}, true, false, false));
  NeighbourSearch<Real> search(exec, box, Real(0.1));
  DeviceArray<Vec3<Real>> d(backend, x);
  try {
    search.sort(d.cview());
    ADD_FAILURE() << "expected a DomainCheckError";
  } catch (const DomainCheckError& e) {
    EXPECT_EQ(e.count(), count);
    EXPECT_EQ(e.firstIndex(), first);
    const Vec3<Real> p = x[static_cast<std::size_t>(first)];
    for (int k = 0; k < 3; ++k) {
      if (std::isnan(p[k]))
        EXPECT_TRUE(std::isnan(e.firstPosition()[k]));
      else
        EXPECT_EQ(e.firstPosition()[k], double(p[k]));
    }
    const std::string what = e.what();
    EXPECT_NE(what.find("particle " + std::to_string(first)), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(count) + " particle"), std::string::npos) << what;
  }
  // The error leaves the search usable: a valid set sorts afterwards.
  DeviceArray<Vec3<Real>> ok(backend, std::vector<Vec3<Real>>{Vec3<Real>{Real(0.5), Real(0.5), Real(0.5)}});
  EXPECT_NO_THROW(search.sort(ok.cview()));
}

TEST_P(DomainReport, OutsideTheMarginIsReportedNotDropped)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  std::vector<Vec3d> x = test::randomIn(test::makeBox({0, 0, 0}, {1, 1, 1}, false, false, false), 1000, 11);
  x[417] = Vec3d{0.5, 1.2, 0.5};   // beyond the 0.1 margin in y
  x[800] = Vec3d{0.5, 0.5, -0.3};  // and in z
  x[900] = Vec3d{7.5, 0.5, 0.5};   // far out along the periodic x: wraps, fine
  expectReport<double>(GetParam(), x, 2, 417);
  expectReport<float>(GetParam(), test::castPositions<float>(x), 2, 417);
}

TEST_P(DomainReport, NaNAndInfinityAreReported)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  std::vector<Vec3d> x = test::randomIn(test::makeBox({0, 0, 0}, {1, 1, 1}, false, false, false), 500, 12);
  x[3] = Vec3d{std::nan(""), 0.5, 0.5};  // NaN on the periodic axis
  x[10] = Vec3d{0.5, 0.5, std::nan("")};
  x[499] = Vec3d{std::numeric_limits<double>::infinity(), 0.5, 0.5};
  expectReport<double>(GetParam(), x, 3, 3);
  expectReport<float>(GetParam(), test::castPositions<float>(x), 3, 3);
}

INSTANTIATE_TEST_SUITE_P(Backends, CellWalk, ::testing::ValuesIn(test::allBackends()), test::backendParamName);
INSTANTIATE_TEST_SUITE_P(Backends, DomainReport, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

}  // namespace
}  // namespace gcsph::sph
