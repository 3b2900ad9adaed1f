// DeviceArray (resize, copies, host round trip, move), copies between memory spaces and
// parallelFor, on every back-end.
#include "parallel/DeviceArray.hpp"

#include "common/Backends.hpp"
#include "parallel/DeviceMemory.hpp"
#include "parallel/ParallelFor.hpp"

#include <algorithm>
#include <cstdint>
#include <gtest/gtest.h>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace gcsph::parallel {
namespace {

class DeviceArrayTest : public ::testing::TestWithParam<Backend> {};

std::vector<double> ramp(int n, double scale)
{
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    v[static_cast<std::size_t>(i)] = scale * i + 0.25;
  return v;
}

TEST_P(DeviceArrayTest, HostRoundTrip)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const auto host = ramp(1001, 0.5);
  DeviceArray<double> a(GetParam(), host);
  EXPECT_EQ(a.size(), 1001);
  EXPECT_EQ(a.space(), GetParam());
  EXPECT_EQ(a.toHost(), host);
}

TEST_P(DeviceArrayTest, ResizeKeepsPrefixAndNeverShrinksTheAllocation)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const auto host = ramp(100, 1.0);
  DeviceArray<double> a(GetParam(), host);
  const double* before = a.data();
  a.resize(10);
  EXPECT_EQ(a.size(), 10);
  EXPECT_EQ(a.data(), before); // shrinking keeps the allocation
  a.resize(100);
  EXPECT_EQ(a.data(), before); // growing back within capacity does not reallocate
  EXPECT_EQ(a.toHost(), host); // and the bytes are still there
  a.resize(5000);              // a real reallocation copies the old contents
  const auto grown = a.toHost();
  ASSERT_EQ(grown.size(), 5000u);
  EXPECT_TRUE(std::equal(host.begin(), host.end(), grown.begin()));
  EXPECT_THROW(a.resize(-1), std::invalid_argument);
}

TEST_P(DeviceArrayTest, ResizeForRefillGrowsWithAnEighthOfHeadroom)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  DeviceArray<int> a(GetParam());
  a.resizeForRefill(800);
  EXPECT_EQ(a.size(), 800);
  EXPECT_EQ(a.capacity(), 900);  // 800 + 800 / 8
  const int* first = a.data();
  for (const Index n : {850, 900, 10, 899}) {  // within the headroom: the same allocation
    a.resizeForRefill(n);
    EXPECT_EQ(a.size(), n);
    EXPECT_EQ(a.data(), first) << n;
  }
  a.resizeForRefill(901);  // past it: a new allocation, again with headroom
  EXPECT_EQ(a.capacity(), 901 + 901 / 8);
  a.resizeForRefill(1000);  // the array is usable whole
  std::vector<int> v(1000);
  std::iota(v.begin(), v.end(), 7);
  DeviceArray<int> src(GetParam(), v);
  copyBytes(GetParam(), a.data(), GetParam(), src.data(), src.bytes());
  EXPECT_EQ(a.toHost(), v);
  EXPECT_THROW(a.resizeForRefill(-1), std::invalid_argument);
}

TEST_P(DeviceArrayTest, CopyIsDeepAndMoveEmptiesTheSource)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const auto host = ramp(257, 2.0);
  DeviceArray<double> a(GetParam(), host);
  DeviceArray<double> b(a);
  EXPECT_NE(a.data(), b.data());
  b.copyFromHost(ramp(257, -1.0));
  EXPECT_EQ(a.toHost(), host);
  EXPECT_EQ(b.toHost(), ramp(257, -1.0));

  DeviceArray<double> c(std::move(a));
  EXPECT_EQ(c.toHost(), host);
  EXPECT_EQ(a.size(), 0);
  EXPECT_EQ(a.data(), nullptr);

  DeviceArray<double> d(GetParam(), 3);
  d = std::move(c);
  EXPECT_EQ(d.toHost(), host);
  d = b; // copy assignment
  EXPECT_EQ(d.toHost(), ramp(257, -1.0));
}

TEST_P(DeviceArrayTest, CopiesBetweenSpacesAndZero)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const auto host = ramp(4099, 3.0);
  DeviceArray<double> onCpu(Backend::cpu, host);
  DeviceArray<double> there(GetParam());
  there.assign(onCpu); // host -> space
  DeviceArray<double> again(GetParam(), 0);
  again.assign(there); // space -> space
  DeviceArray<double> back(Backend::cpu);
  back.assign(again); // space -> host
  EXPECT_EQ(back.toHost(), host);

  std::vector<double> raw(host.size(), 0.0);
  copyBytes(GetParam(), again.data(), Backend::cpu, raw.data(), 8); // the first element only
  const auto partly = again.toHost();
  EXPECT_EQ(partly[0], 0.0);
  EXPECT_EQ(partly[1], host[1]);

  again.zero();
  EXPECT_EQ(again.toHost(), std::vector<double>(host.size(), 0.0));
  DeviceArray<double> empty(GetParam(), 0);
  EXPECT_TRUE(empty.empty());
  EXPECT_TRUE(empty.toHost().empty());
}

struct Square {
  Span<double> out;
  GCSPH_HD void operator()(Index i) const { out[i] = static_cast<double>(i) * static_cast<double>(i); }
};

// A lambda, as physics kernels are written; defined in a free function so nvcc accepts
// it as an extended lambda.
void addOffset(const Exec& exec, Span<double> v, double offset)
{
  parallelFor(exec, v.size(), [=] GCSPH_HD(Index i) { v[i] += offset; });
}

TEST_P(DeviceArrayTest, ParallelForVisitsEveryIndexOnce)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  for (Index n : {1, 255, 256, 257, 100003}) {
    SCOPED_TRACE(n);
    DeviceArray<double> a(exec, n);
    a.zero();
    parallelFor(exec, n, Square{a.view()});
    addOffset(exec, a.view(), 0.5);
    const auto h = a.toHost();
    for (Index i = 0; i < n; ++i)
      ASSERT_EQ(h[static_cast<std::size_t>(i)], double(i) * double(i) + 0.5) << i;
  }
  // n = 0 launches nothing (an empty grid would be a CUDA error).
  DeviceArray<double> none(exec, 0);
  EXPECT_NO_THROW(parallelFor(exec, 0, Square{none.view()}));
  EXPECT_NO_THROW(synchronize(exec));
}

// memoryInUse: the host has no figure (0); on the device 256 MiB more are in use while a
// 256 MiB array lives (the driver rounds allocations up to pages: at least the size).
TEST_P(DeviceArrayTest, MemoryInUseSeesAnAllocation)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  if (GetParam() == Backend::cpu) {
    EXPECT_EQ(memoryInUse(Backend::cpu), 0u);
    return;
  }
  const std::size_t before = memoryInUse(GetParam());
  const std::size_t bytes = std::size_t(256) << 20;
  std::size_t during = 0;
  {
    DeviceArray<std::uint8_t> big(GetParam(), static_cast<Index>(bytes));
    during = memoryInUse(GetParam());
  }
  EXPECT_GE(during, before + bytes);
  EXPECT_LT(during, before + bytes + (std::size_t(64) << 20));
  EXPECT_LT(memoryInUse(GetParam()), during);
}

INSTANTIATE_TEST_SUITE_P(Parallel, DeviceArrayTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

} // namespace
} // namespace gcsph::parallel
