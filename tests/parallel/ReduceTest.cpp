// reduceSum / reduceMin / reduceMax for int32, int64, float, double, Vec3f and Vec3d on
// every back-end: empty, n = 1, non-powers of two and sizes around the CPU chunk and the
// CUDA grid cap. The CUDA results are compared with the CPU's on the same input (integers
// and min/max exactly, floating sums to rounding), and every result is checked to be
// bit-identical when repeated, and on the CPU independent of the thread count.
#include "common/Backends.hpp"
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/Vec3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <omp.h>
#include <random>
#include <vector>

namespace gcsph::parallel {
namespace {

class ReduceTest : public ::testing::TestWithParam<Backend> {};

enum class Kind { sum, min, max };

template <class T> struct ComponentOf {
  using type = T;
};
template <class R> struct ComponentOf<gcsph::Vec3<R>> {
  using type = R;
};

template <class T> struct FromArray {
  const T* p;
  GCSPH_HD T operator()(Index i) const { return p[i]; }
};

template <class T> std::vector<T> randomData(Index n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::vector<T> v(static_cast<std::size_t>(n));
  for (auto& x : v) {
    if constexpr (std::is_same_v<T, std::int32_t>) {
      x = std::uniform_int_distribution<std::int32_t>(-1000, 1000)(rng);
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      x = std::uniform_int_distribution<std::int64_t>(-1'000'000'000'000, 1'000'000'000'000)(rng);
    } else if constexpr (std::is_arithmetic_v<T>) {
      x = static_cast<T>(std::uniform_real_distribution<double>(-1.0, 1.0)(rng));
    } else {
      using R = typename ComponentOf<T>::type;
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      x = T{static_cast<R>(u(rng)), static_cast<R>(u(rng)), static_cast<R>(u(rng))};
    }
  }
  return v;
}

template <class T> T runReduce(Backend b, Kind k, const std::vector<T>& host)
{
  const Exec exec{b};
  DeviceArray<T> d(b, host);
  Workspace ws(b);
  const FromArray<T> f{d.data()};
  const Index n = d.size();
  switch (k) {
  case Kind::sum:
    return reduceSum<T>(exec, n, f, ws);
  case Kind::min:
    return reduceMin<T>(exec, n, f, ws);
  default:
    return reduceMax<T>(exec, n, f, ws);
  }
}

// Components of a scalar or a Vec3, for uniform checks.
template <class T> std::vector<long double> components(const T& v)
{
  // long double holds every int64 and every double exactly.
  if constexpr (std::is_arithmetic_v<T>)
    return {static_cast<long double>(v)};
  else
    return {static_cast<long double>(v.x), static_cast<long double>(v.y), static_cast<long double>(v.z)};
}

template <class T> bool bitEqual(const T& a, const T& b)
{
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Exact reference in long double (exact for the integers used here) and sum of |x| per
// component (the scale of the rounding error of a floating sum).
template <class T>
void reference(Kind k, const std::vector<T>& host, std::vector<long double>& ref, std::vector<long double>& absSum)
{
  const std::size_t nc = components(T{}).size();
  ref.assign(nc, 0.0L);
  absSum.assign(nc, 0.0L);
  if (k != Kind::sum) {
    using C = typename ComponentOf<T>::type;
    const long double init = k == Kind::min ? static_cast<long double>(detail::ReduceLimits<C>::highest())
                                            : static_cast<long double>(detail::ReduceLimits<C>::lowest());
    ref.assign(nc, init);
  }
  for (const T& x : host) {
    const auto c = components(x);
    for (std::size_t j = 0; j < nc; ++j) {
      const long double v = c[j];
      if (k == Kind::sum)
        ref[j] += v;
      if (k == Kind::min)
        ref[j] = std::min(ref[j], v);
      if (k == Kind::max)
        ref[j] = std::max(ref[j], v);
      absSum[j] += std::fabs(v);
    }
  }
}

template <class T> void checkReductions(Backend b)
{
  constexpr bool exact = std::is_integral_v<T>;
  using C = typename ComponentOf<T>::type;
  const double eps = std::numeric_limits<C>::epsilon();
  const Index cap = detail::cudaReduceBlock * detail::cudaReduceMaxBlocks;
  for (Index n : {0, 1, 2, 7, 255, 4095, 4096, 4097, 100003, cap - 1, cap + 1, (1 << 20) + 3}) {
    const auto host = randomData<T>(n, static_cast<unsigned>(n) + 17u);
    for (Kind k : {Kind::sum, Kind::min, Kind::max}) {
      SCOPED_TRACE(::testing::Message() << "n = " << n << ", kind " << static_cast<int>(k));
      std::vector<long double> ref, absSum;
      reference(k, host, ref, absSum);
      const T got = runReduce(b, k, host);
      const T again = runReduce(b, k, host);
      EXPECT_TRUE(bitEqual(got, again)) << "not deterministic";
      const auto g = components(got);
      for (std::size_t j = 0; j < g.size(); ++j) {
        if (exact || k != Kind::sum || n == 0) {
          EXPECT_EQ(g[j], ref[j]) << "component " << j;
        } else {
          // Sequential chunks of 4096 (CPU) or a tree (CUDA): error well below n eps sum|x|.
          EXPECT_NEAR(static_cast<double>(g[j]), static_cast<double>(ref[j]),
                      64.0 * eps * static_cast<double>(absSum[j]) + 1e-300)
              << "component " << j;
        }
      }
      if (b != Backend::cpu) {
        // The device against the CPU on the same input.
        const auto cpu = components(runReduce(Backend::cpu, k, host));
        for (std::size_t j = 0; j < g.size(); ++j) {
          if (exact || k != Kind::sum)
            EXPECT_EQ(g[j], cpu[j]) << "cuda vs cpu, component " << j;
          else
            EXPECT_NEAR(static_cast<double>(g[j]), static_cast<double>(cpu[j]),
                        64.0 * eps * static_cast<double>(absSum[j]))
                << "cuda vs cpu";
        }
      }
    }
  }
}

TEST_P(ReduceTest, Int32)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkReductions<std::int32_t>(GetParam());
}
TEST_P(ReduceTest, Int64)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkReductions<std::int64_t>(GetParam());
}
TEST_P(ReduceTest, Float)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkReductions<float>(GetParam());
}
TEST_P(ReduceTest, Double)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkReductions<double>(GetParam());
}
TEST_P(ReduceTest, Vec3f)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkReductions<gcsph::Vec3f>(GetParam());
}
TEST_P(ReduceTest, Vec3d)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkReductions<gcsph::Vec3d>(GetParam());
}

// A GCSPH_HD lambda as the functor (how physics code calls it), in a free function so
// that nvcc accepts it as an extended lambda.
double sumOfIndices(const Exec& exec, Index n, Workspace& ws)
{
  return reduceSum<double>(
      exec, n, [] GCSPH_HD(Index i) { return static_cast<double>(i); }, ws);
}
std::int64_t maxOfSquares(const Exec& exec, Index n, Workspace& ws)
{
  return reduceMax<std::int64_t>(
      exec, n, [] GCSPH_HD(Index i) { return static_cast<std::int64_t>(i) * static_cast<std::int64_t>(i); }, ws);
}

TEST_P(ReduceTest, LambdaFunctorsAndWorkspaceReuse)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  Workspace ws(GetParam());
  const Index n = 3'000'001;
  EXPECT_EQ(sumOfIndices(exec, n, ws), 0.5 * double(n) * double(n - 1)); // exact: all partials are integers < 2^53
  const long warm = ws.allocationCount();
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(maxOfSquares(exec, n, ws), std::int64_t(n - 1) * (n - 1));
  EXPECT_EQ(ws.allocationCount(), warm) << "a warm workspace must not allocate again";
}

TEST(ParallelReduceCpu, ResultDoesNotDependOnTheThreadCount)
{
  const auto host = randomData<double>(1'000'003, 5u);
  const int threads = omp_get_max_threads();
  const double many = runReduce(Backend::cpu, Kind::sum, host);
  omp_set_num_threads(1);
  const double one = runReduce(Backend::cpu, Kind::sum, host);
  omp_set_num_threads(threads);
  EXPECT_TRUE(bitEqual(many, one)) << many << " vs " << one;
}

TEST(ParallelReduceCpu, WorkspaceOfAnotherBackendIsRejected)
{
  Workspace ws(Backend::cuda); // allocates nothing, so this works without a device
  EXPECT_THROW(reduceSum<double>(Exec::cpu(), 10, FromArray<double>{nullptr}, ws), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Parallel, ReduceTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

} // namespace
} // namespace gcsph::parallel
