// SumByKey on every back-end: per-key sums of doubles and Vec3d against a long-double
// reference, keys past nKeys ignored and counted, empty keys summed to zero, one key and
// many keys (one segment per key), results bit-identical when repeated and, on the CPU,
// whatever the thread count; CUDA against the CPU on the same input; a warm SumByKey
// allocates no more.
#include "common/Backends.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/SumByKey.hpp"
#include "parallel/Vec3.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <omp.h>
#include <random>
#include <vector>

namespace gcsph::parallel {
namespace {

class SumByKeyTest : public ::testing::TestWithParam<Backend> {
protected:
  void SetUp() override { GCSPH_SKIP_IF_UNAVAILABLE(GetParam()); }
};

struct KeyOf {
  const std::uint32_t* k;
  GCSPH_HD std::uint32_t operator()(Index i) const { return k[i]; }
};
struct ValueOf {
  const Vec3d* v;
  GCSPH_HD Vec3d operator()(Index i) const { return v[i]; }
};

struct Input {
  std::vector<std::uint32_t> keys;
  std::vector<Vec3d> values;
};

// Keys in [0, keyRange): those >= nKeys are to be ignored.
Input randomInput(Index n, std::uint32_t keyRange, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::uint32_t> key(0, keyRange - 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Input in;
  for (Index i = 0; i < n; ++i) {
    in.keys.push_back(key(rng));
    in.values.push_back(Vec3d{u(rng), u(rng), 1e3 * u(rng)});
  }
  return in;
}

std::vector<Vec3d> run(Backend b, const Input& in, std::uint32_t nKeys, SumByKey& sum, std::vector<Index>* counts = nullptr)
{
  const Exec exec{b};
  const DeviceArray<std::uint32_t> keys(b, in.keys);
  const DeviceArray<Vec3d> values(b, in.values);
  DeviceArray<Vec3d> out(b, static_cast<Index>(nKeys));
  sum(exec, static_cast<Index>(in.keys.size()), nKeys, KeyOf{keys.data()}, ValueOf{values.data()}, out.view());
  if (counts)
    *counts = sum.counts();
  return out.toHost();
}

bool bitEqual(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3d)) == 0;
}

void check(Backend b, Index n, std::uint32_t nKeys, std::uint32_t keyRange)
{
  SCOPED_TRACE(::testing::Message() << "n = " << n << ", nKeys = " << nKeys << ", keys < " << keyRange);
  const Input in = randomInput(n, keyRange, static_cast<unsigned>(n) * 31u + nKeys);
  SumByKey sum(b);
  std::vector<Index> counts;
  const auto got = run(b, in, nKeys, sum, &counts);
  ASSERT_EQ(got.size(), nKeys);
  std::vector<long double> ref(3 * nKeys, 0.0L), scale(3 * nKeys, 0.0L);
  std::vector<Index> refCount(nKeys + 1, 0);
  for (Index i = 0; i < n; ++i) {
    const std::uint32_t k = in.keys[static_cast<std::size_t>(i)];
    if (k >= nKeys) {
      ++refCount[nKeys];
      continue;
    }
    ++refCount[k];
    for (int c = 0; c < 3; ++c) {
      ref[3 * k + c] += in.values[static_cast<std::size_t>(i)][c];
      scale[3 * k + c] += std::fabs(in.values[static_cast<std::size_t>(i)][c]);
    }
  }
  EXPECT_EQ(counts, refCount);
  for (std::uint32_t k = 0; k < nKeys; ++k)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(got[k][c], static_cast<double>(ref[3 * k + c]), 64 * 2.2e-16 * static_cast<double>(scale[3 * k + c]))
          << "key " << k << " component " << c;
  EXPECT_TRUE(bitEqual(got, run(b, in, nKeys, sum))) << "not deterministic";
  if (b == Backend::cpu) {
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    SumByKey serial(b);
    const auto one = run(b, in, nKeys, serial);
    omp_set_num_threads(threads);
    EXPECT_TRUE(bitEqual(got, one)) << "depends on the thread count";
  } else {
    SumByKey cpuSum(Backend::cpu);
    const auto cpu = run(Backend::cpu, in, nKeys, cpuSum);
    for (std::uint32_t k = 0; k < nKeys; ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[k][c], cpu[k][c], 64 * 2.2e-16 * static_cast<double>(scale[3 * k + c]))
            << "cuda vs cpu, key " << k;
  }
}

TEST_P(SumByKeyTest, MatchesTheReferenceForFewAndManyKeys)
{
  check(GetParam(), 0, 3, 3);
  check(GetParam(), 1, 1, 1);
  check(GetParam(), 1000, 1, 3);             // one key, two thirds ignored
  check(GetParam(), 20011, 2, 2);            // segments past the CPU chunk
  check(GetParam(), 100003, 5, 9);           // ignored keys of several values
  check(GetParam(), 50000, 300, 300);        // more keys than one radix digit
  check(GetParam(), 10, 40, 40);             // most keys empty
}

TEST_P(SumByKeyTest, NoKeysIgnoresEverything)
{
  const Input in = randomInput(100, 4, 7);
  SumByKey sum(GetParam());
  std::vector<Index> counts;
  EXPECT_TRUE(run(GetParam(), in, 0, sum, &counts).empty());
  EXPECT_EQ(counts, std::vector<Index>{100});
}

TEST_P(SumByKeyTest, AWarmSumAllocatesNoMore)
{
  const Input in = randomInput(30000, 6, 3);
  SumByKey sum(GetParam());
  run(GetParam(), in, 4, sum);
  const long warm = sum.workspaceAllocations();
  for (int k = 0; k < 3; ++k)
    run(GetParam(), in, 4, sum);
  EXPECT_EQ(sum.workspaceAllocations(), warm);
}

TEST_P(SumByKeyTest, RejectsAnOutputOfTheWrongSize)
{
  const Exec exec{GetParam()};
  const Input in = randomInput(10, 2, 1);
  const DeviceArray<std::uint32_t> keys(GetParam(), in.keys);
  const DeviceArray<Vec3d> values(GetParam(), in.values);
  DeviceArray<Vec3d> out(GetParam(), 1);
  SumByKey sum(GetParam());
  EXPECT_THROW(sum(exec, 10, 2u, KeyOf{keys.data()}, ValueOf{values.data()}, out.view()), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Backends, SumByKeyTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

} // namespace
} // namespace gcsph::parallel
