#include "core/BackgroundTask.hpp"

#include <chrono>
#include <iostream>
#include <utility>

namespace gcsph::core {

BackgroundTask::BackgroundTask(FailureHandler onUncollectedFailure)
    : onUncollectedFailure_(std::move(onUncollectedFailure))
{
  if (!onUncollectedFailure_)
    onUncollectedFailure_ = [](const std::string& what) { std::cerr << "gcsph error (background task): " << what << '\n'; };
}

BackgroundTask::~BackgroundTask()
{
  if (!future_.valid())
    return;
  try {
    future_.get();  // blocks until the job is done
  } catch (const std::exception& e) {
    onUncollectedFailure_(e.what());
  } catch (...) {
    onUncollectedFailure_("unknown exception");
  }
}

void BackgroundTask::start(Job job, std::optional<std::string>* previous)
{
  std::optional<std::string> last = wait();
  if (previous)
    *previous = std::move(last);
  future_ = std::async(std::launch::async, std::move(job));
}

std::optional<std::string> BackgroundTask::collect()
{
  if (!future_.valid() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return std::nullopt;
  return future_.get();  // get() leaves the future invalid, also when it throws
}

std::optional<std::string> BackgroundTask::wait()
{
  if (!future_.valid())
    return std::nullopt;
  return future_.get();
}

}  // namespace gcsph::core
