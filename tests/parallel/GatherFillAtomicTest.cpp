// iota, gather (permutations and repeated indices, element sizes 1 to 40 bytes), fill,
// and atomicAdd under contention (int32, uint32, float, double), on every back-end, the
// CUDA results compared with the CPU's on the same input.
#include "common/Backends.hpp"
#include "parallel/Algorithms.hpp"
#include "parallel/Atomic.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/Vec3.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <numeric>
#include <random>
#include <vector>

namespace gcsph::parallel {
namespace {

class GatherFillTest : public ::testing::TestWithParam<Backend> {};
class AtomicTest : public ::testing::TestWithParam<Backend> {};

// 40 bytes, 8-byte aligned: a particle record larger than any word.
struct Record {
  double a[4];
  std::int32_t b;
  std::int32_t c;
  bool operator==(const Record&) const = default;
};
// 3 bytes, 1-byte aligned: forces the byte path.
struct Rgb {
  std::uint8_t r, g, b;
  bool operator==(const Rgb&) const = default;
};

template <class T> T makeValue(std::size_t i)
{
  if constexpr (std::is_same_v<T, Record>) {
    const double d = static_cast<double>(i);
    return Record{{d, -d, 0.5 * d, d * d}, static_cast<std::int32_t>(i), -static_cast<std::int32_t>(i)};
  } else if constexpr (std::is_same_v<T, Rgb>) {
    return Rgb{static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i >> 8), static_cast<std::uint8_t>(i * 7)};
  } else if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<T>(i * 3 + 1);
  } else {
    using R = decltype(T{}.x);
    return T{static_cast<R>(i), static_cast<R>(2 * i), static_cast<R>(i) + R(0.5)};
  }
}

template <class T> std::vector<T> runGather(Backend b, const std::vector<T>& src, const std::vector<Index>& map)
{
  const Exec exec{b};
  DeviceArray<T> s(b, src);
  DeviceArray<Index> m(b, map);
  DeviceArray<T> d(exec, m.size());
  gather(exec, s.cview(), m.cview(), d.view());
  return d.toHost();
}

template <class T> void checkGather(Backend b)
{
  const Index n = 100003;
  std::vector<T> src(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < src.size(); ++i)
    src[i] = makeValue<T>(i);
  std::vector<Index> perm(src.size());
  std::iota(perm.begin(), perm.end(), Index{0});
  std::shuffle(perm.begin(), perm.end(), std::mt19937(1));
  std::vector<Index> repeats(5000); // fewer outputs than inputs, indices repeated
  for (std::size_t i = 0; i < repeats.size(); ++i)
    repeats[i] = static_cast<Index>((i * i) % src.size());
  for (const auto* map : {&perm, &repeats}) {
    std::vector<T> ref(map->size());
    for (std::size_t i = 0; i < ref.size(); ++i)
      ref[i] = src[static_cast<std::size_t>((*map)[i])];
    const auto got = runGather(b, src, *map);
    EXPECT_TRUE(got == ref) << "gather of " << sizeof(T) << "-byte elements";
    if (b != Backend::cpu) {
      EXPECT_TRUE(got == runGather(Backend::cpu, src, *map));
    }
  }
}

TEST_P(GatherFillTest, Gather)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkGather<double>(GetParam());
  checkGather<float>(GetParam());
  checkGather<std::int8_t>(GetParam());
  checkGather<std::uint16_t>(GetParam());
  checkGather<gcsph::Vec3d>(GetParam());
  checkGather<gcsph::Vec3f>(GetParam());
  checkGather<Record>(GetParam());
  checkGather<Rgb>(GetParam());
}

TEST_P(GatherFillTest, GatherSizeMismatchThrows)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  DeviceArray<double> s(exec, 10), d(exec, 5);
  DeviceArray<Index> m(exec, 6);
  EXPECT_THROW(gather(exec, s.cview(), m.cview(), d.view()), std::invalid_argument);
}

template <class T> void checkFill(Backend b, T value)
{
  const Exec exec{b};
  for (Index n : {0, 1, 1000, 65537}) {
    DeviceArray<T> d(exec, n);
    d.zero();
    fill(exec, d.view(), value);
    EXPECT_TRUE(d.toHost() == std::vector<T>(static_cast<std::size_t>(n), value)) << sizeof(T) << " bytes, n " << n;
  }
}

TEST_P(GatherFillTest, Fill)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkFill<double>(GetParam(), -2.75);
  checkFill<float>(GetParam(), 1e-3f);
  checkFill<Index>(GetParam(), -7);
  checkFill<std::uint8_t>(GetParam(), 0xa5);
  checkFill<gcsph::Vec3d>(GetParam(), gcsph::Vec3d{1.0, -2.0, 3.5});
  checkFill<gcsph::Vec3f>(GetParam(), gcsph::Vec3f{1.0f, -2.0f, 3.5f});
  checkFill<Record>(GetParam(), makeValue<Record>(12345));
  checkFill<Rgb>(GetParam(), makeValue<Rgb>(777));
}

TEST_P(GatherFillTest, Iota)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  for (Index n : {0, 1, 257, 1 << 20}) {
    DeviceArray<Index> v(GetParam(), n);
    iota(Exec{GetParam()}, v.view());
    std::vector<Index> ref(static_cast<std::size_t>(n));
    std::iota(ref.begin(), ref.end(), Index{0});
    EXPECT_EQ(v.toHost(), ref);
  }
}

// ----- atomics: n increments spread over a few counters, so many threads collide.

constexpr int counterCount = 8;

template <class T> struct AddToCounters {
  T* counters;
  T increment;
  GCSPH_HD void operator()(Index i) const { atomicAdd(counters + (i % counterCount), increment); }
};

// Every increment of one counter returns a distinct old value: a permutation of 0..n-1.
struct FetchAdd {
  std::int32_t* counter;
  std::int32_t* old;
  GCSPH_HD void operator()(Index i) const { old[i] = atomicAdd(counter, std::int32_t{1}); }
};

template <class T> std::vector<T> runCounters(Backend b, Index n, T increment)
{
  const Exec exec{b};
  DeviceArray<T> c(exec, counterCount);
  c.zero();
  parallelFor(exec, n, AddToCounters<T>{c.data(), increment});
  return c.toHost();
}

template <class T> void checkCounters(Backend b, T increment)
{
  const Index n = 1 << 20;
  const auto got = runCounters<T>(b, n, increment);
  // Exact for every type: the floating increments are powers of two and the totals stay
  // below 2^24 (float) units of the increment.
  const T expected = static_cast<T>(increment * static_cast<T>(n / counterCount));
  for (int k = 0; k < counterCount; ++k)
    EXPECT_EQ(got[static_cast<std::size_t>(k)], expected) << "counter " << k;
  if (b != Backend::cpu) {
    EXPECT_TRUE(got == runCounters<T>(Backend::cpu, n, increment));
  }
}

TEST_P(AtomicTest, AddUnderContention)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkCounters<std::int32_t>(GetParam(), -3);
  checkCounters<std::uint32_t>(GetParam(), 5u);
  checkCounters<float>(GetParam(), 0.25f);
  checkCounters<double>(GetParam(), 0.5);
}

TEST_P(AtomicTest, ReturnsTheOldValue)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  const Index n = 200000;
  DeviceArray<std::int32_t> counter(exec, 1), old(exec, n);
  counter.zero();
  parallelFor(exec, n, FetchAdd{counter.data(), old.data()});
  EXPECT_EQ(counter.toHost()[0], n);
  auto h = old.toHost();
  std::sort(h.begin(), h.end());
  std::vector<std::int32_t> ref(static_cast<std::size_t>(n));
  std::iota(ref.begin(), ref.end(), 0);
  EXPECT_TRUE(h == ref) << "the returned old values are not 0..n-1";
}

INSTANTIATE_TEST_SUITE_P(Parallel, GatherFillTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);
INSTANTIATE_TEST_SUITE_P(Parallel, AtomicTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

} // namespace
} // namespace gcsph::parallel
