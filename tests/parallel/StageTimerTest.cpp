// StageTimer: stage names in order of first appearance, entry counts, time following the
// work queued between the marks (device time on CUDA), more marks than the event pool
// holds, and a disabled timer that records nothing; on every back-end.
#include "common/Backends.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/StageTimer.hpp"

#include <gtest/gtest.h>
#include <stdexcept>

namespace gcsph::parallel {
namespace {

class StageTimerTest : public ::testing::TestWithParam<Backend> {};

struct Busy {
  Span<double> out;
  int iterations;
  GCSPH_HD void operator()(Index i) const
  {
    double x = out[i];
    for (int k = 0; k < iterations; ++k)
      x = x * 0.999999 + 1e-6;
    out[i] = x;
  }
};

void work(const Exec& exec, DeviceArray<double>& a, int repeats)
{
  for (int r = 0; r < repeats; ++r)
    parallelFor(exec, a.size(), Busy{a.view(), exec.onDevice() ? 20000 : 2000});
}

TEST_P(StageTimerTest, AttributesTheQueuedWorkToItsStage)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  DeviceArray<double> a(exec.backend, exec.onDevice() ? 200000 : 2000);
  work(exec, a, 1);  // warm up (first launch)
  StageTimer timer(exec, true);
  for (int step = 0; step < 3; ++step) {
    timer.mark("heavy");
    work(exec, a, 8);
    timer.mark("light");
    work(exec, a, 1);
    timer.finish();
    work(exec, a, 4);  // between finish and the next mark: counted nowhere
  }
  const auto stages = timer.totals();
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0].name, "heavy");
  EXPECT_EQ(stages[1].name, "light");
  EXPECT_EQ(stages[0].count, 3);
  EXPECT_EQ(stages[1].count, 3);
  EXPECT_GT(stages[1].seconds, 0.0);
  EXPECT_GT(stages[0].seconds, 2.0 * stages[1].seconds) << "8 times the work of 'light'";
}

TEST_P(StageTimerTest, KeepsCountingPastThePool)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  StageTimer timer(exec, true);
  for (int k = 0; k < 10000; ++k)
    timer.mark(k % 2 == 0 ? "even" : "odd");
  timer.finish();
  const auto stages = timer.totals();
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0].count, 5000);
  EXPECT_EQ(stages[1].count, 5000);
  EXPECT_GE(stages[0].seconds, 0.0);
}

TEST_P(StageTimerTest, ScopeEndsItsStageOnEveryExit)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  const Exec exec{GetParam()};
  DeviceArray<double> a(exec.backend, exec.onDevice() ? 200000 : 2000);
  StageTimer timer(exec, true);
  const auto run = [&](bool fail) {
    const StageTimer::Scope s(timer, "scoped");
    work(exec, a, 1);
    if (fail)
      throw std::runtime_error("early exit");
  };
  run(false);
  EXPECT_THROW(run(true), std::runtime_error);
  // An interval is counted once the mark after it exists: without the scope's finish() on
  // the throw, the second "scoped" would still be open here and count 1.
  const auto stages = timer.totals();
  ASSERT_EQ(stages.size(), 1u);
  EXPECT_EQ(stages[0].name, "scoped");
  EXPECT_EQ(stages[0].count, 2);
}

TEST_P(StageTimerTest, DisabledRecordsNothing)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  StageTimer timer(Exec{GetParam()}, false);
  timer.mark("a");
  timer.finish();
  EXPECT_FALSE(timer.enabled());
  EXPECT_TRUE(timer.totals().empty());
}

INSTANTIATE_TEST_SUITE_P(Parallel, StageTimerTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

}  // namespace
}  // namespace gcsph::parallel
