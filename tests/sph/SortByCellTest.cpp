// Sort by cell: keys ascending, a true permutation, stable within a cell (equal keys in
// input order), deterministic (same permutation twice), CUDA equal to the CPU.
#include "common/Backends.hpp"
#include "sph/CellGrid.hpp"
#include "sph/NeighbourSearchTestSupport.hpp"
#include "sph/SortByCell.hpp"
#include "particles/ParticleKind.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace gcsph::sph {
namespace {

using parallel::Backend;
using parallel::DeviceArray;
using parallel::Exec;

class SortByCellTest : public ::testing::TestWithParam<Backend> {};

struct SortResult {
  std::vector<std::uint32_t> keys;
  std::vector<Index> permutation;
};

template <class Real>
SortResult sortOn(Backend backend, const CellGrid<Real>& grid, const std::vector<Vec3<Real>>& x,
                  const std::vector<particles::ParticleKind>& kinds = {})
{
  const Exec exec{backend};
  parallel::Workspace ws(backend);
  DeviceArray<Vec3<Real>> d(backend, x);
  DeviceArray<std::uint32_t> keys(backend, d.size());
  DeviceArray<Index> perm(backend, d.size());
  DeviceArray<particles::ParticleKind> k(backend, kinds);
  sortByCell(exec, grid, d.cview(), keys.view(), perm.view(), ws, k.cview());
  return SortResult{keys.toHost(), perm.toHost()};
}

template <class Real>
void checkSort(Backend backend)
{
  // Many particles per cell (coarse cells) so stability is really exercised.
  const auto box = test::makeBox({0, 0, 0}, {1, 1, 1}, true, false, true);
  const auto grid = CellGrid<Real>::make(test::castBox<Real>(box), Real(0.3));
  const auto x = test::castPositions<Real>(test::randomIn(box, 20000, 21));
  const auto r = sortOn(backend, grid, x);
  ASSERT_EQ(r.keys.size(), x.size());
  EXPECT_TRUE(std::is_sorted(r.keys.begin(), r.keys.end()));
  std::vector<Index> seen = r.permutation;
  std::sort(seen.begin(), seen.end());
  std::vector<Index> iota(x.size());
  std::iota(iota.begin(), iota.end(), 0);
  ASSERT_EQ(seen, iota) << "not a permutation";
  for (std::size_t k = 0; k < x.size(); ++k) {
    ASSERT_EQ(r.keys[k], grid.key(x[static_cast<std::size_t>(r.permutation[k])]));
    if (k > 0 && r.keys[k] == r.keys[k - 1]) {
      ASSERT_LT(r.permutation[k - 1], r.permutation[k]) << "not stable";
    }
  }
  // Deterministic: the same input gives the same permutation, and so does the CPU.
  const auto again = sortOn(backend, grid, x);
  EXPECT_EQ(again.permutation, r.permutation);
  if (backend == Backend::cuda) {
    EXPECT_EQ(sortOn(Backend::cpu, grid, x).permutation, r.permutation);
  }

  // Sorting an already sorted set is the identity.
  std::vector<Vec3<Real>> sorted(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) sorted[k] = x[static_cast<std::size_t>(r.permutation[k])];
  EXPECT_EQ(sortOn(backend, grid, sorted).permutation, iota);
}

TEST_P(SortByCellTest, StableDeterministicPermutationFloat)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkSort<float>(GetParam());
}

TEST_P(SortByCellTest, StableDeterministicPermutationDouble)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkSort<double>(GetParam());
}

TEST_P(SortByCellTest, CoincidentParticlesKeepTheirOrder)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const auto box = test::makeBox({0, 0, 0}, {1, 1, 1}, false, false, false);
  const auto grid = CellGrid<double>::make(box, 0.1);
  std::vector<Vec3d> x;
  for (int k = 0; k < 300; ++k) x.push_back(k % 2 ? Vec3d{0.55, 0.55, 0.55} : Vec3d{0.05, 0.05, 0.05});
  const auto r = sortOn(GetParam(), grid, x);
  for (int k = 0; k < 150; ++k) {
    EXPECT_EQ(r.permutation[static_cast<std::size_t>(k)], 2 * k);
    EXPECT_EQ(r.permutation[static_cast<std::size_t>(150 + k)], 2 * k + 1);
  }
}

TEST_P(SortByCellTest, EmptySetSortsToNothing)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const auto grid = CellGrid<double>::make(test::makeBox({0, 0, 0}, {1, 1, 1}, false, false, false), 0.1);
  const auto r = sortOn(GetParam(), grid, std::vector<Vec3d>{});
  EXPECT_TRUE(r.keys.empty());
  EXPECT_TRUE(r.permutation.empty());
}

TEST_P(SortByCellTest, FluidFirstInOneSortIsThePartitionThenTheSort)
{
  // The solver's order (FluidSolver.hpp step 1): a stable partition, fluid first, then the
  // stable sort by cell; sortByCell with the kinds gives it in one sort, bit for bit, and
  // the cell keys (not the sort's combined ones), on both back-ends.
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  using particles::ParticleKind;
  const auto box = test::makeBox({0, 0, 0}, {1, 1, 1}, true, false, true);
  const auto grid = CellGrid<double>::make(box, 0.3);
  const auto x = test::randomIn(box, 20000, 23);
  std::vector<ParticleKind> kinds(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    kinds[i] = i % 3 == 0 ? ParticleKind::fluid : (i % 3 == 1 ? ParticleKind::wall : ParticleKind::solidSurface);
  // The reference: partition, then sort the partitioned positions by cell alone.
  std::vector<Index> partition;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kinds[i] == ParticleKind::fluid) partition.push_back(static_cast<Index>(i));
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kinds[i] != ParticleKind::fluid) partition.push_back(static_cast<Index>(i));
  std::vector<Vec3d> partitioned;
  for (const Index i : partition) partitioned.push_back(x[static_cast<std::size_t>(i)]);
  const auto bySort = sortOn(Backend::cpu, grid, partitioned);
  std::vector<Index> reference(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) reference[k] = partition[static_cast<std::size_t>(bySort.permutation[k])];

  const auto r = sortOn(GetParam(), grid, x, kinds);
  EXPECT_EQ(r.permutation, reference);
  EXPECT_EQ(r.keys, bySort.keys) << "the keys are the cells'";
  // And it is not the plain sort by cell: fluid and the others interleave there.
  EXPECT_NE(sortOn(GetParam(), grid, x).permutation, reference);
}

INSTANTIATE_TEST_SUITE_P(Backends, SortByCellTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

}  // namespace
}  // namespace gcsph::sph
