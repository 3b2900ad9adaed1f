#pragma once
// BackgroundTask: at most one job at a time on a host thread, so that the caller goes on
// while it runs (gcsphSolve writes its time folders this way: the step loop does not wait
// for the disk, issue 7, "writes overlap compute"). Jobs run one after the other, in the
// order given: start() first waits for the previous job. A job's exception is kept and
// thrown, unchanged, from the call that collects it: start() of the next job, wait(), or
// collect() once it has finished. A job returns a string (e.g. the log line the caller
// prints when it learns the job is done).
//
//   core::BackgroundTask task;
//   task.start([=] { write(snapshot); return "Wrote time 0.5"; });  // returns at once
//   ... compute ...
//   if (auto line = task.collect()) log.info(*line);              // finished? (never blocks)
//   task.wait();                                                   // before the end
//
// The destructor waits for a running job (a time folder is never left half-written by an
// exception elsewhere unwinding the caller) and passes an uncollected failure to the
// handler given at construction (it cannot throw), by default to std::cerr.
#include <exception>
#include <functional>
#include <future>
#include <optional>
#include <string>

namespace gcsph::core {

class BackgroundTask {
public:
  using Job = std::function<std::string()>;
  using FailureHandler = std::function<void(const std::string& what)>;

  explicit BackgroundTask(FailureHandler onUncollectedFailure = {});
  ~BackgroundTask();
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;

  // Waits for the previous job (returning nothing of it but its failure, thrown) and
  // starts `job` on a new host thread. The previous job's result, if not collected, is
  // returned through `previous` when given.
  void start(Job job, std::optional<std::string>* previous = nullptr);
  // The result of a finished job not yet collected; nothing while it runs or when there
  // is none. Rethrows the job's exception.
  std::optional<std::string> collect();
  // Waits for the running job and returns its result (nothing if there was none, or it
  // was collected). Rethrows its exception.
  std::optional<std::string> wait();
  // A job was started and not yet collected.
  bool pending() const { return future_.valid(); }

private:
  std::future<std::string> future_;
  FailureHandler onUncollectedFailure_;
};

}  // namespace gcsph::core
