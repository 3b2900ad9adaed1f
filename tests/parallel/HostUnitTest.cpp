// A host-only translation unit (SOURCES, never compiled by nvcc). It checks the contract
// of Algorithms.hpp for such units: the non-template algorithms (scan, sort, iota, gather,
// fill) work with every back-end because they are compiled in Algorithms.cpp, while the
// functor templates (parallelFor, reductions) throw an actionable error with a CUDA Exec.
#include "common/Backends.hpp"
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/ParallelFor.hpp"

#include <gtest/gtest.h>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__CUDACC__)
#error "HostUnitTest.cpp must stay a host-only translation unit (SOURCES, not KERNEL_SOURCES)"
#endif

namespace gcsph::parallel {
namespace {

struct Twice {
  double* out;
  void operator()(Index i) const { out[i] = 2.0 * i; }
};
struct Half {
  double operator()(Index i) const { return 0.5 * i; }
};

template <class Call> std::string messageOf(Call call)
{
  try {
    call();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(ParallelHostUnit, FunctorTemplatesWithCudaThrowAnActionableError)
{
  // Neither call reaches a device: they throw before, so this runs without a GPU.
  Workspace ws(Backend::cuda);
  const std::string reduce = messageOf([&] { reduceSum<double>(Exec::cuda(), 10, Half{}, ws); });
  EXPECT_NE(reduce.find("not compiled by nvcc"), std::string::npos) << reduce;
  EXPECT_NE(reduce.find("KERNEL_SOURCES"), std::string::npos) << reduce;
  EXPECT_NE(reduce.find("reduceSum"), std::string::npos) << reduce;
  const std::string loop = messageOf([&] { parallelFor(Exec::cuda(), 10, Twice{nullptr}); });
  EXPECT_NE(loop.find("KERNEL_SOURCES"), std::string::npos) << loop;
}

class HostUnitTest : public ::testing::TestWithParam<Backend> {};

TEST_P(HostUnitTest, NonTemplateAlgorithmsRunOnEveryBackend)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  Workspace ws(GetParam());
  const Index n = 50001;
  std::vector<std::uint32_t> keysHost(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
    keysHost[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>((i * 7919) % 97);
  DeviceArray<std::uint32_t> keys(GetParam(), keysHost);
  DeviceArray<Index> order(exec, n);
  iota(exec, order.view());
  stableSortByKey(exec, keys.view(), order.view(), ws, 7);

  // Reorder a field by the sort, as the particle store does, and check it is sorted.
  std::vector<double> fieldHost(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
    fieldHost[static_cast<std::size_t>(i)] = static_cast<double>(keysHost[static_cast<std::size_t>(i)]);
  DeviceArray<double> field(GetParam(), fieldHost), sorted(exec, n);
  gather(exec, field.cview(), order.cview(), sorted.view());
  const auto s = sorted.toHost();
  const auto k = keys.toHost();
  for (Index i = 0; i < n; ++i)
    ASSERT_EQ(s[static_cast<std::size_t>(i)], static_cast<double>(k[static_cast<std::size_t>(i)]));

  DeviceArray<Index> counts(exec, n), offsets(exec, n);
  fill(exec, counts.view(), Index{3});
  EXPECT_EQ(exclusiveScan(exec, counts.cview(), offsets.view(), ws), 3 * n);
  const auto o = offsets.toHost();
  for (Index i = 0; i < n; ++i)
    ASSERT_EQ(o[static_cast<std::size_t>(i)], 3 * i);
}

INSTANTIATE_TEST_SUITE_P(Parallel, HostUnitTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

} // namespace
} // namespace gcsph::parallel
