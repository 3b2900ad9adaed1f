// exclusiveScan (Index and int64, in place and not) and stableSortByKey (random 32-bit
// keys up to 10^6 elements, many equal keys, few key bits, sorted and constant input) on
// every back-end. References are std::exclusive_scan and std::stable_sort; the CUDA
// results are also compared with the CPU's on the same input, exactly.
#include "common/Backends.hpp"
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"

#include <algorithm>
#include <cstdint>
#include <gtest/gtest.h>
#include <numeric>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace gcsph::parallel {
namespace {

class ScanTest : public ::testing::TestWithParam<Backend> {};
class SortTest : public ::testing::TestWithParam<Backend> {};

template <class T> std::pair<std::vector<T>, T> runScan(Backend b, const std::vector<T>& host, bool inPlace)
{
  const Exec exec{b};
  Workspace ws(b);
  DeviceArray<T> in(b, host);
  if (inPlace) {
    const T total = exclusiveScan(exec, in.cview(), in.view(), ws);
    return {in.toHost(), total};
  }
  DeviceArray<T> out(b, in.size());
  const T total = exclusiveScan(exec, in.cview(), out.view(), ws);
  EXPECT_EQ(in.toHost(), host) << "an out-of-place scan must not change its input";
  return {out.toHost(), total};
}

template <class T> void checkScans(Backend b, T maxValue)
{
  for (Index n : {0, 1, 5, 32767, 32768, 32769, 100001, 1 << 20}) {
    std::mt19937 rng(static_cast<unsigned>(n) * 7u + 1u);
    std::vector<T> host(static_cast<std::size_t>(n));
    for (auto& x : host)
      x = static_cast<T>(std::uniform_int_distribution<std::int64_t>(0, maxValue)(rng));
    std::vector<T> ref(host.size());
    std::exclusive_scan(host.begin(), host.end(), ref.begin(), T{0});
    const T refTotal = std::accumulate(host.begin(), host.end(), T{0});
    for (bool inPlace : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "n = " << n << (inPlace ? ", in place" : ""));
      const auto [got, total] = runScan(b, host, inPlace);
      EXPECT_EQ(total, refTotal);
      EXPECT_EQ(got, ref);
      if (b != Backend::cpu) {
        const auto [cpu, cpuTotal] = runScan(Backend::cpu, host, inPlace);
        EXPECT_EQ(got, cpu);
        EXPECT_EQ(total, cpuTotal);
      }
    }
  }
}

TEST_P(ScanTest, Index)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkScans<Index>(GetParam(), 60); // neighbour counts per particle
}

TEST_P(ScanTest, Int64)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkScans<std::int64_t>(GetParam(), std::int64_t{1} << 40); // totals far beyond the Index range
}

TEST_P(ScanTest, SizeMismatchThrows)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  Workspace ws(GetParam());
  DeviceArray<Index> in(exec, 10), out(exec, 9);
  EXPECT_THROW(exclusiveScan(exec, in.cview(), out.view(), ws), std::invalid_argument);
}

TEST_P(ScanTest, IndexOverflowIsReported)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  Workspace ws(GetParam());
  for (Index n : {4, 100000}) {
    std::vector<Index> host(static_cast<std::size_t>(n), Index{1} << 29); // 4 * 2^29 = 2^31 > Index max
    DeviceArray<Index> a(GetParam(), host);
    EXPECT_THROW(exclusiveScan(Exec{GetParam()}, a.cview(), a.view(), ws), std::overflow_error) << n;
    EXPECT_EQ(a.toHost(), host) << "nothing is written when the total overflows";
  }
}

// ----- stable sort

using KeyValues = std::pair<std::vector<std::uint32_t>, std::vector<Index>>;

KeyValues runSort(Backend b, const std::vector<std::uint32_t>& keys, int keyBits)
{
  const Exec exec{b};
  Workspace ws(b);
  DeviceArray<std::uint32_t> k(b, keys);
  DeviceArray<Index> v(exec, k.size());
  iota(exec, v.view());
  stableSortByKey(exec, k.view(), v.view(), ws, keyBits);
  return {k.toHost(), v.toHost()};
}

KeyValues referenceSort(const std::vector<std::uint32_t>& keys, int keyBits)
{
  const std::uint32_t mask = keyBits == 32 ? ~0u : (1u << keyBits) - 1u;
  std::vector<Index> order(keys.size());
  std::iota(order.begin(), order.end(), Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
    return (keys[static_cast<std::size_t>(a)] & mask) < (keys[static_cast<std::size_t>(b)] & mask);
  });
  std::vector<std::uint32_t> sorted(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
    sorted[i] = keys[static_cast<std::size_t>(order[i])];
  return {sorted, order};
}

void checkSort(Backend b, const std::vector<std::uint32_t>& keys, int keyBits)
{
  const auto got = runSort(b, keys, keyBits);
  const auto ref = referenceSort(keys, keyBits);
  EXPECT_TRUE(got.first == ref.first) << "keys differ from std::stable_sort";
  EXPECT_TRUE(got.second == ref.second) << "permutation differs from std::stable_sort";
  if (b != Backend::cpu) {
    const auto cpu = runSort(Backend::cpu, keys, keyBits);
    EXPECT_TRUE(got.second == cpu.second) << "CUDA and CPU permutations differ";
  }
}

std::vector<std::uint32_t> randomKeys(Index n, std::uint32_t maxKey, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::uint32_t> u(0, maxKey);
  std::vector<std::uint32_t> k(static_cast<std::size_t>(n));
  for (auto& x : k)
    x = u(rng);
  return k;
}

TEST_P(SortTest, RandomKeysUpToAMillion)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  for (Index n : {0, 1, 2, 3, 1000, 40000, 1'000'000}) {
    SCOPED_TRACE(n);
    checkSort(GetParam(), randomKeys(n, 0xffffffffu, 11u + static_cast<unsigned>(n)), 32);
  }
}

TEST_P(SortTest, ManyEqualKeysKeepTheirOrder)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  for (Index n : {100, 200003}) {
    SCOPED_TRACE(n);
    checkSort(GetParam(), randomKeys(n, 15u, 3u), 32);                                       // ~n/16 equal keys each
    checkSort(GetParam(), std::vector<std::uint32_t>(static_cast<std::size_t>(n), 42u), 32); // all equal
  }
}

TEST_P(SortTest, FewKeyBitsIgnoreTheHigherBits)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  // Cell keys of a 64^3 grid: 18 bits; then keys with garbage above bit 12.
  checkSort(GetParam(), randomKeys(300007, (1u << 18) - 1u, 5u), 18);
  checkSort(GetParam(), randomKeys(70001, 0xffffffffu, 6u), 12);
  checkSort(GetParam(), randomKeys(50000, 1u, 7u), 1);
}

TEST_P(SortTest, SortedAndReversedInput)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  std::vector<std::uint32_t> k(100000);
  for (std::size_t i = 0; i < k.size(); ++i)
    k[i] = static_cast<std::uint32_t>(i / 3);
  checkSort(GetParam(), k, 32);
  std::reverse(k.begin(), k.end());
  checkSort(GetParam(), k, 32);
}

TEST_P(SortTest, BadArgumentsThrowAndWarmWorkspaceDoesNotAllocate)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  Workspace ws(GetParam());
  DeviceArray<std::uint32_t> k(GetParam(), randomKeys(100000, 1000u, 9u));
  DeviceArray<Index> v(exec, 99999);
  EXPECT_THROW(stableSortByKey(exec, k.view(), v.view(), ws), std::invalid_argument);
  v.resize(100000);
  EXPECT_THROW(stableSortByKey(exec, k.view(), v.view(), ws, 0), std::invalid_argument);
  EXPECT_THROW(stableSortByKey(exec, k.view(), v.view(), ws, 33), std::invalid_argument);
  Workspace other(GetParam() == Backend::cpu ? Backend::cuda : Backend::cpu);
  EXPECT_THROW(stableSortByKey(exec, k.view(), v.view(), other), std::invalid_argument);

  // A time loop: sort, scan, sort again on the same sizes; only the first round allocates.
  DeviceArray<Index> ones(GetParam(), std::vector<Index>(100000, 1));
  DeviceArray<Index> offsets(exec, 100000);
  long warm = -1;
  for (int step = 0; step < 3; ++step) {
    iota(exec, v.view());
    stableSortByKey(exec, k.view(), v.view(), ws);
    EXPECT_EQ(exclusiveScan(exec, ones.cview(), offsets.view(), ws), 100000);
    if (step == 0)
      warm = ws.allocationCount();
  }
  EXPECT_GT(warm, 0);
  EXPECT_EQ(ws.allocationCount(), warm);
}

INSTANTIATE_TEST_SUITE_P(Parallel, ScanTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);
INSTANTIATE_TEST_SUITE_P(Parallel, SortTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

} // namespace
} // namespace gcsph::parallel
