// BackgroundTask.hpp: the caller goes on while a job runs, jobs run in order one at a
// time, a job's failure reaches the caller unchanged, and the destructor waits.
#include "core/BackgroundTask.hpp"

#include "core/Error.hpp"

#include <atomic>
#include <chrono>
#include <gtest/gtest.h>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace gcsph::core {
namespace {

using namespace std::chrono_literals;

// A gate the test opens: a job blocked on it is still running, for certain.
struct Gate {
  std::atomic<bool> open{false};
  void wait() const
  {
    while (!open.load())
      std::this_thread::sleep_for(1ms);
  }
};

TEST(BackgroundTask, TheCallerGoesOnWhileTheJobRunsAndCollectsItsResultOnceDone)
{
  Gate gate;
  BackgroundTask task;
  task.start([&] {
    gate.wait();
    return std::string("Wrote time 0.5");
  });
  // start() returned although the job cannot finish before the gate opens.
  EXPECT_TRUE(task.pending());
  EXPECT_FALSE(task.collect().has_value());
  EXPECT_TRUE(task.pending());
  gate.open = true;
  EXPECT_EQ(task.wait().value(), "Wrote time 0.5");
  EXPECT_FALSE(task.pending());
  EXPECT_FALSE(task.wait().has_value());
  EXPECT_FALSE(task.collect().has_value());
}

TEST(BackgroundTask, CollectReturnsAFinishedJobsResultWithoutWaiting)
{
  BackgroundTask task;
  task.start([] { return std::string("done"); });
  std::optional<std::string> r;
  for (int i = 0; i < 5000 && !r; ++i) {
    r = task.collect();
    if (!r)
      std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(r.value(), "done");
  EXPECT_FALSE(task.pending());
}

TEST(BackgroundTask, JobsRunOneAtATimeInTheOrderGivenAndAnUncollectedResultIsHandedBack)
{
  std::vector<int> order;
  std::mutex m;
  std::atomic<int> running{0};
  std::atomic<int> most{0};
  BackgroundTask task;
  std::vector<std::string> results;
  for (int k = 0; k < 20; ++k) {
    std::optional<std::string> previous;
    task.start(
        [&, k] {
          const int now = ++running;
          most = std::max(most.load(), now);
          std::this_thread::sleep_for(1ms);
          {
            std::lock_guard<std::mutex> lock(m);
            order.push_back(k);
          }
          --running;
          return std::to_string(k);
        },
        &previous);
    if (previous)
      results.push_back(*previous);
  }
  results.push_back(task.wait().value());
  EXPECT_EQ(most.load(), 1);
  ASSERT_EQ(order.size(), 20u);
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(order[static_cast<std::size_t>(k)], k);
    EXPECT_EQ(results[static_cast<std::size_t>(k)], std::to_string(k));
  }
}

TEST(BackgroundTask, AJobsFailureIsThrownUnchangedByTheCallThatCollectsIt)
{
  BackgroundTask task;
  task.start([]() -> std::string { throw Error("cannot write time folder '0.5': disk full"); });
  try {
    task.wait();
    FAIL() << "the job's failure was not thrown";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cannot write time folder '0.5': disk full");
  }
  EXPECT_FALSE(task.pending());

  // ... by the next start(), which then does not start its job.
  bool secondRan = false;
  task.start([]() -> std::string { throw Error("first"); });
  EXPECT_THROW(task.start([&] {
    secondRan = true;
    return std::string();
  }),
               Error);
  EXPECT_FALSE(task.pending());
  EXPECT_FALSE(secondRan);

  // ... by collect(), once the job is done.
  task.start([]() -> std::string { throw Error("third"); });
  bool thrown = false;
  for (int i = 0; i < 5000 && !thrown; ++i) {
    try {
      if (!task.collect())
        std::this_thread::sleep_for(1ms);
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "third");
      thrown = true;
    }
  }
  EXPECT_TRUE(thrown);
}

TEST(BackgroundTask, TheDestructorWaitsForTheJobAndReportsAnUncollectedFailure)
{
  std::atomic<bool> finished{false};
  {
    BackgroundTask task;
    task.start([&] {
      std::this_thread::sleep_for(50ms);
      finished = true;
      return std::string();
    });
  }
  EXPECT_TRUE(finished.load());

  std::vector<std::string> reported;
  {
    BackgroundTask task([&](const std::string& what) { reported.push_back(what); });
    task.start([]() -> std::string {
      std::this_thread::sleep_for(20ms);
      throw Error("cannot rename '.0.5.tmp-1' to '0.5'");
    });
  }
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0], "cannot rename '.0.5.tmp-1' to '0.5'");

  // A collected failure is not reported again.
  reported.clear();
  {
    BackgroundTask task([&](const std::string& what) { reported.push_back(what); });
    task.start([]() -> std::string { throw Error("once"); });
    EXPECT_THROW(task.wait(), Error);
  }
  EXPECT_TRUE(reported.empty());
}

}  // namespace
}  // namespace gcsph::core
